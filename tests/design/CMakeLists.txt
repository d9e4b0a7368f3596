# tests for design (chanfrac_add_test(...) per file)
chanfrac_add_test(test_design SOURCES test_design.cpp LIBS design model surrogate wells)
