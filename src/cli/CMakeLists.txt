# cli: the only place that includes CLI11 and prints. One subcommand per file.
add_executable(chanfrac main.cpp cmd_conductivity.cpp cmd_table.cpp cmd_design.cpp cmd_campaign.cpp
               cmd_report.cpp cmd_dem.cpp cmd_dem_cell.cpp)
target_link_libraries(chanfrac PRIVATE model surrogate wells design campaign report dem_engine
                      chanfrac_warnings chanfrac_options chanfrac_version CLI11::CLI11 fmt::fmt
                      tomlplusplus::tomlplusplus chanfrac_json)
target_sources(chanfrac PRIVATE cmd_dem_triaxial.cpp)
target_sources(chanfrac PRIVATE cmd_dem_pillar.cpp)
