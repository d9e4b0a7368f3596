# tests for cli (chanfrac_add_test(...) per file)
chanfrac_add_test(test_conductivity_cli SOURCES test_conductivity_cli.cpp LIBS model)
chanfrac_add_test(test_table_cli SOURCES test_table_cli.cpp LIBS surrogate)
chanfrac_add_test(test_design_cli SOURCES test_design_cli.cpp LIBS surrogate chanfrac_hdf5)

# Shell tests of the command-line conventions (issue 19/20): install, exit codes, typos, stdout checks.
add_test(NAME test_install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(test_install PROPERTIES LABELS "cli;install")
add_test(NAME test_cli_conventions
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_conventions.sh $<TARGET_FILE:chanfrac>
                 $<TARGET_FILE:bench_dem> $<TARGET_FILE:bench_design> ${PROJECT_SOURCE_DIR})
set_tests_properties(test_cli_conventions PROPERTIES LABELS "cli")
