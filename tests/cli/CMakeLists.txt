# Tests of the chanfrac executable (chanfrac_add_test(... CLI) per file): each runs the built binary.
chanfrac_add_test(test_conductivity_cli SOURCES test_conductivity_cli.cpp LIBS model CLI)
chanfrac_add_test(test_table_cli SOURCES test_table_cli.cpp LIBS surrogate nlohmann_json::nlohmann_json CLI)
chanfrac_add_test(test_design_cli SOURCES test_design_cli.cpp LIBS surrogate chanfrac_hdf5 nlohmann_json::nlohmann_json
                  CLI)
chanfrac_add_test(test_report_cli SOURCES test_report_cli.cpp LIBS surrogate CLI)
# Every `dem` subcommand on tiny configs (seconds each): exit 0, output files, sane numbers; bad config exit 2.
chanfrac_add_test(test_dem_cli SOURCES test_dem_cli.cpp LIBS nlohmann_json::nlohmann_json CLI LABELS dem)

# The campaign CLI end to end (points come from campaign_driver, tests/campaign).
chanfrac_add_test(test_campaign_cli SOURCES test_campaign_cli.cpp test_robustness_cli.cpp LIBS surrogate CLI)
target_compile_definitions(test_campaign_cli PRIVATE CAMPAIGN_DRIVER="$<TARGET_FILE:campaign_driver>")
add_dependencies(test_campaign_cli campaign_driver)

# data/plans/ci.toml end to end on the real DEM: chanfrac campaign run (threads, mpirun -np 2, SIGKILL +
# resume) and chanfrac design on the table (~30-40 s of CPU).
chanfrac_add_test(test_campaign_ci SOURCES test_campaign_ci.cpp LIBS surrogate CLI LABELS "campaign;dem")
target_compile_definitions(test_campaign_ci PRIVATE CAMPAIGN_MPIRUN="${MPIEXEC_EXECUTABLE}")
chanfrac_whole_stack_test(test_campaign_ci)
if(CHANFRAC_WITH_MPI)
  target_compile_definitions(test_campaign_ci PRIVATE CHANFRAC_HAVE_MPI=1)
endif()

# Table schema 3 on the real DEM: closed, per-seed and conventional datasets = the store; design reads them.
chanfrac_add_test(test_campaign_schema3 SOURCES test_campaign_schema3.cpp
                  LIBS campaign surrogate model nlohmann_json::nlohmann_json CLI LABELS "campaign;dem")

# Shell tests of the command-line conventions (issue 19/20): install, exit codes, typos, stdout checks.
add_test(NAME test_install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(test_install PROPERTIES LABELS "cli;install")
add_test(NAME test_cli_conventions
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_conventions.sh $<TARGET_FILE:chanfrac>
                 $<TARGET_FILE:bench_dem> $<TARGET_FILE:bench_design> ${PROJECT_SOURCE_DIR})
set_tests_properties(test_cli_conventions PROPERTIES LABELS "cli")
chanfrac_whole_stack_test(test_cli_conventions)  # its MPI hand-over case starts chanfrac-mpi-campaign (MPI_Init)

# design streams json/csv/stages well by well (issue 19 item 9): identical to the whole documents; /dev/full.
chanfrac_add_test(test_design_stream_cli SOURCES test_design_stream_cli.cpp
                  LIBS design surrogate wells nlohmann_json::nlohmann_json CLI)
