# Every dependency comes from a Debian package (tools/setup.sh installs them).
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(doctest REQUIRED)
find_package(NLopt REQUIRED)
find_package(GSL REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)
# FFTW3 ships a pkg-config file but no CMake package on Debian; dem_engine's half-space links it PRIVATE.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
if(CHANFRAC_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
endif()

# HDF5's CMake module gives variables, not a target; wrap them once.
add_library(chanfrac_hdf5 INTERFACE)
target_include_directories(chanfrac_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(chanfrac_hdf5 INTERFACE ${HDF5_DEFINITIONS})
target_link_libraries(chanfrac_hdf5 INTERFACE ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
