cmake_minimum_required(VERSION 3.25)
project(chanfrac VERSION 0.1.0 LANGUAGES C CXX)

# chanfrac: channel-fracturing design (see README.md and the design document in ../shared/DESIGN.md).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CHANFRAC_WERROR "Treat warnings as errors" OFF)
option(CHANFRAC_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(CHANFRAC_WITH_MPI "Build the MPI campaign runner" ON)
option(CHANFRAC_BUILD_TESTS "Build the doctest unit tests" ON)
option(CHANFRAC_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; preset fuzz)" OFF)
option(CHANFRAC_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)
# A named x86-64 micro-architecture level for every target (preset release-v3: x86-64-v3 = AVX2, FMA, BMI2;
# Haswell and later, Zen and later). The binary then needs that level: never -march=native in a shipped build.
set(CHANFRAC_ARCH "" CACHE STRING "x86-64 level to compile for (-march=LEVEL, e.g. x86-64-v3); empty = generic x86-64")

include(cmake/warnings.cmake)
include(cmake/dependencies.cmake)

# Provenance: the git commit baked into every table the campaign writes, refreshed at every build
# (cmake/version.cmake), not only at configure time.
set(CHANFRAC_VERSION_HEADER ${PROJECT_BINARY_DIR}/generated/chanfrac_version.hpp)
set(CHANFRAC_VERSION_ARGS -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DTEMPLATE=${PROJECT_SOURCE_DIR}/cmake/version.hpp.in
    -DOUTPUT=${CHANFRAC_VERSION_HEADER} -DPROJECT_VERSION=${PROJECT_VERSION})
execute_process(COMMAND ${CMAKE_COMMAND} ${CHANFRAC_VERSION_ARGS} -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake)
add_custom_target(chanfrac_version_header
                  COMMAND ${CMAKE_COMMAND} ${CHANFRAC_VERSION_ARGS} -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
                  BYPRODUCTS ${CHANFRAC_VERSION_HEADER}
                  COMMENT "Refreshing the git commit in chanfrac_version.hpp" VERBATIM)
add_library(chanfrac_version INTERFACE)
target_include_directories(chanfrac_version INTERFACE ${PROJECT_BINARY_DIR}/generated)
add_dependencies(chanfrac_version chanfrac_version_header)

add_subdirectory(dem_engine)
add_subdirectory(surrogate)
add_subdirectory(src)
add_subdirectory(tools)
include(cmake/install.cmake)

if(CHANFRAC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
