# Fuzz targets for the well reader, the table reader and the plan parser (issue 19). Two builds:
#  - every build: fuzz_replay_<target> replays the committed corpus tests/fuzz/corpus/<target> (seeds and
#    every reproducer found) through the same entry point with the normal compiler, as a ctest test;
#  - CHANFRAC_FUZZ=ON (preset `fuzz`, clang): fuzz_<target> linked with libFuzzer for real fuzzing, e.g.
#      build/fuzz/tests/fuzz/fuzz_wells -runs=1000000 tests/fuzz/corpus/wells
#    (README "Fuzzing"; tools/fuzz.sh runs all three briefly).
set(CHANFRAC_FUZZ_TARGETS wells table plan)
set(fuzz_libs_wells wells)
set(fuzz_libs_table surrogate)
# The plan parser (plan.cpp, plan_parse.cpp, point.cpp, cell_config.cpp) without the rest of the campaign library
# (runner, store, MPI); its [resolution] keys are the channel cell's one key table
# (dem_engine/channel_cell_config.cpp), so it links dem_engine: the static link pulls only that table and
# what it calls.
set(fuzz_libs_plan surrogate model dem_engine fmt::fmt tomlplusplus::tomlplusplus)
set(fuzz_sources_plan ${PROJECT_SOURCE_DIR}/src/campaign/plan.cpp ${PROJECT_SOURCE_DIR}/src/campaign/plan_parse.cpp
                      ${PROJECT_SOURCE_DIR}/src/campaign/point.cpp
                      ${PROJECT_SOURCE_DIR}/src/campaign/cell_config.cpp ${PROJECT_SOURCE_DIR}/src/campaign/stage_range.cpp)
foreach(t IN LISTS CHANFRAC_FUZZ_TARGETS)
  if(CHANFRAC_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp ${fuzz_sources_${t}})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${t} fuzz_${t}.cpp replay_main.cpp ${fuzz_sources_${t}})
    add_test(NAME fuzz_replay_${t} COMMAND fuzz_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    set_tests_properties(fuzz_replay_${t} PROPERTIES LABELS "fuzz")
    chanfrac_whole_stack_test(fuzz_replay_${t})  # HDF5 and toml++ frames need whole stacks to be named
  endif()
  target_link_libraries(fuzz_${t} PRIVATE ${fuzz_libs_${t}} chanfrac_warnings chanfrac_options)
  target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR}/src)
endforeach()
