# Benchmark drivers (built with the project; run by hand, never as timed tests).
add_executable(bench_design bench_design.cpp)
target_link_libraries(bench_design PRIVATE design wells surrogate model chanfrac_warnings chanfrac_options
                      chanfrac_version)
target_include_directories(bench_design PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_design PRIVATE CHANFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(bench_dem bench_dem.cpp)
target_link_libraries(bench_dem PRIVATE dem_engine chanfrac_warnings chanfrac_options chanfrac_version)
target_compile_definitions(bench_dem PRIVATE CHANFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
