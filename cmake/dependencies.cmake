# Every dependency comes from a Debian package (tools/setup.sh installs them).
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(doctest REQUIRED)
find_package(NLopt REQUIRED)
find_package(GSL REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
# HDF5 statically by default: Debian's shared libhdf5 needs libcurl and its TLS, Kerberos and LDAP stack
# (~30 libraries, for the ROS3 driver chanfrac never uses) at every process start; the static archive
# brings only the objects chanfrac calls (no curl), plus libsz, libaec and libz. README "Install".
option(CHANFRAC_HDF5_STATIC "Link HDF5 statically (faster start-up, no libcurl)" ON)
set(HDF5_USE_STATIC_LIBRARIES ${CHANFRAC_HDF5_STATIC})
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)
# FFTW3 ships a pkg-config file but no CMake package on Debian; dem_engine's half-space links it PRIVATE.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(nlohmann_json 3 REQUIRED)
if(CHANFRAC_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
endif()

# HDF5's CMake module gives variables, not a target; wrap them once.
add_library(chanfrac_hdf5 INTERFACE)
target_include_directories(chanfrac_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(chanfrac_hdf5 INTERFACE ${HDF5_DEFINITIONS})
target_link_libraries(chanfrac_hdf5 INTERFACE ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
