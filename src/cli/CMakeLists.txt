# cli: the only place that includes CLI11 and prints. One subcommand per file, compiled once into
# chanfrac_cli; main.cpp is the entry point of both executables, program_*.cpp say which commands each has.
add_library(chanfrac_cli STATIC cmd_conductivity.cpp cmd_table.cpp cmd_design.cpp cmd_campaign.cpp cmd_report.cpp
            cmd_wells.cpp cmd_dem.cpp cmd_dem_cell.cpp cmd_dem_triaxial.cpp cmd_dem_pillar.cpp cmd_dem_calibrate_proppant.cpp cmd_dem_profile.cpp cmd_dem_stages_figure.cpp cmd_completion.cpp cli_tree.cpp
            mpi_handover.cpp table_path.cpp)
target_include_directories(chanfrac_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The table lookup (table_path.hpp) finds an install's share/chanfrac relative to its bin/.
include(GNUInstallDirs)
file(RELATIVE_PATH chanfrac_bin_to_data /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_DATADIR}/chanfrac)
target_compile_definitions(chanfrac_cli PRIVATE CHANFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           CHANFRAC_BIN_TO_DATA="${chanfrac_bin_to_data}")
target_link_libraries(chanfrac_cli PUBLIC model surrogate wells design campaign report dem_engine calibration text
                      chanfrac_json CLI11::CLI11 fmt::fmt
                      PRIVATE chanfrac_warnings chanfrac_options chanfrac_version tomlplusplus::tomlplusplus)

# chanfrac: every command; links no MPI (`ldd chanfrac | grep -c mpi` is 0, tests/cli/test_install).
add_executable(chanfrac main.cpp program_chanfrac.cpp)
target_link_libraries(chanfrac PRIVATE chanfrac_cli chanfrac_warnings chanfrac_options chanfrac_version)
target_link_options(chanfrac PRIVATE LINKER:--as-needed)  # no DT_NEEDED for a library nothing calls

# chanfrac-mpi-campaign: `chanfrac campaign run` across MPI ranks; chanfrac execs it under mpirun/srun.
if(CHANFRAC_WITH_MPI)
  add_executable(chanfrac-mpi-campaign main.cpp program_mpi_campaign.cpp)
  target_link_libraries(chanfrac-mpi-campaign PRIVATE chanfrac_cli campaign_mpi chanfrac_warnings
                        chanfrac_options chanfrac_version)
  add_dependencies(chanfrac chanfrac-mpi-campaign)  # `chanfrac campaign run` under mpirun needs it beside
endif()
