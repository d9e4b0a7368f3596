# tests for design (chanfrac_add_test(...) per file)
chanfrac_add_test(test_design SOURCES test_design.cpp LIBS design model surrogate wells)
chanfrac_add_test(test_production SOURCES test_production.cpp LIBS design model)
