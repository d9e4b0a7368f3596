# tests for dem_engine: one executable, closed-form physics checks (each test case well under a second).
chanfrac_add_test(test_dem
  SOURCES test_contact.cpp test_bond.cpp test_servo.cpp test_hertz.cpp test_kernel_laws.cpp test_material_file.cpp
          test_lanes.cpp
  LIBS dem_engine
  LABELS dem)
chanfrac_add_test(test_dem_specimen SOURCES test_specimen.cpp test_measure.cpp LIBS dem_engine LABELS dem)
chanfrac_add_test(test_dem_channel_cell SOURCES test_channel_cell.cpp LIBS dem_engine LABELS dem)
chanfrac_add_test(test_dem_cell_config SOURCES test_channel_cell_config.cpp test_scenario_config.cpp LIBS dem_engine
                  LABELS dem)
chanfrac_add_test(test_dem_triaxial SOURCES test_triaxial.cpp LIBS dem_engine LABELS dem)
chanfrac_add_test(test_dem_pillar SOURCES test_pillar.cpp LIBS dem_engine LABELS dem)
chanfrac_add_test(test_dem_half_space SOURCES test_half_space.cpp test_rock_face.cpp LIBS dem_engine LABELS dem)
chanfrac_add_test(test_dem_channel_cell_half_space SOURCES test_channel_cell_half_space.cpp LIBS dem_engine LABELS dem)
