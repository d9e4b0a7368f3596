# Unit and physics tests (doctest), one executable per area, mirroring the source tree.
add_library(doctest_main OBJECT doctest_main.cpp)
target_link_libraries(doctest_main PUBLIC doctest::doctest)

# chanfrac_add_test(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2 [LABELS l] [CLI])
# CLI: the test runs the chanfrac executable (CHANFRAC_EXE) and is built after it; only tests in
# tests/cli/ do. Every other test links the libraries it tests and never waits for the binary.
function(chanfrac_add_test name)
  cmake_parse_arguments(T "CLI" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:doctest_main>)
  target_link_libraries(${name} PRIVATE ${T_LIBS} doctest::doctest chanfrac_warnings chanfrac_options)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    CHANFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CHANFRAC_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(T_CLI)
    target_compile_definitions(${name} PRIVATE CHANFRAC_EXE="$<TARGET_FILE:chanfrac>")
    add_dependencies(${name} chanfrac)  # keep the binary it runs up to date
  endif()
  add_test(NAME ${name} COMMAND ${name})
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

# chanfrac_whole_stack_test(NAME): the test starts ranks under mpirun, or reads through HDF5 paths that keep
# library blocks (fuzz_replay_table: H5O__chunk_deserialize on a corrupt header). In sanitizer builds their leak reports
# need whole allocation stacks: Debian's OpenMPI libraries have no frame pointers, so ASan's fast unwinder
# stops inside them (or in an MCA component already dlclose'd, "<unknown module>") before reaching a frame
# that tools/sanitizers/lsan-openmpi.supp can name, and OpenMPI's own start-up allocations are then
# reported as leaks. The slower DWARF unwinder keeps the whole stack (docs/robustness.md).
function(chanfrac_whole_stack_test name)
  if(CHANFRAC_SANITIZE)
    set_tests_properties(${name} PROPERTIES
      ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::fast_unwind_on_malloc=0")
  endif()
endfunction()

add_subdirectory(model)
add_subdirectory(surrogate)
add_subdirectory(text)
add_subdirectory(wells)
add_subdirectory(json)
add_subdirectory(design)
add_subdirectory(dem)
add_subdirectory(calibration)
add_subdirectory(campaign)
add_subdirectory(report)
add_subdirectory(cli)
add_subdirectory(fuzz)
