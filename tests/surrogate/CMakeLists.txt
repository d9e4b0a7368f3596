# tests for surrogate (chanfrac_add_test(...) per file)
chanfrac_add_test(test_surrogate_table SOURCES test_table.cpp LIBS surrogate)
