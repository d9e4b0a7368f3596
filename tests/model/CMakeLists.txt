# tests for model (chanfrac_add_test(...) per file)
chanfrac_add_test(test_model SOURCES test_conductivity.cpp test_mesh.cpp test_pulse.cpp test_units.cpp test_gsl.cpp LIBS model)
