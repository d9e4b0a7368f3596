# tests for design (chanfrac_add_test(...) per file)
chanfrac_add_test(test_design SOURCES test_design.cpp LIBS design model surrogate wells)
chanfrac_add_test(test_design_output SOURCES test_design_output.cpp LIBS design model surrogate wells
                  nlohmann_json::nlohmann_json)
chanfrac_add_test(test_production SOURCES test_production.cpp LIBS design model)
chanfrac_add_test(test_uncertainty SOURCES test_uncertainty.cpp LIBS design model surrogate wells)
chanfrac_add_test(test_recommend SOURCES test_recommend.cpp LIBS design model surrogate wells)
chanfrac_add_test(test_cycles SOURCES test_cycles.cpp LIBS design model)
chanfrac_add_test(test_well_production SOURCES test_well_production.cpp LIBS design model surrogate wells)
