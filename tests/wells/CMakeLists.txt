# tests for wells (chanfrac_add_test(...) per file)
chanfrac_add_test(test_wells SOURCES test_wells.cpp LIBS wells)
