# tests for cli (chanfrac_add_test(...) per file)
chanfrac_add_test(test_conductivity_cli SOURCES test_conductivity_cli.cpp LIBS model)
chanfrac_add_test(test_table_cli SOURCES test_table_cli.cpp LIBS surrogate)
chanfrac_add_test(test_design_cli SOURCES test_design_cli.cpp LIBS surrogate chanfrac_hdf5)
