# Unit and physics tests (doctest), one executable per area, mirroring the source tree.
add_library(doctest_main OBJECT doctest_main.cpp)
target_link_libraries(doctest_main PUBLIC doctest::doctest)

# chanfrac_add_test(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2 [LABELS l])
function(chanfrac_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:doctest_main>)
  target_link_libraries(${name} PRIVATE ${T_LIBS} doctest::doctest chanfrac_warnings chanfrac_options)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    CHANFRAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CHANFRAC_BINARY_DIR="${PROJECT_BINARY_DIR}"
    CHANFRAC_EXE="$<TARGET_FILE:chanfrac>")
  add_dependencies(${name} chanfrac)  # CLI tests run the binary: keep it up to date
  add_test(NAME ${name} COMMAND ${name})
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

add_subdirectory(model)
add_subdirectory(surrogate)
add_subdirectory(text)
add_subdirectory(wells)
add_subdirectory(design)
add_subdirectory(dem)
add_subdirectory(campaign)
add_subdirectory(report)
add_subdirectory(cli)
add_subdirectory(fuzz)
