# surrogate: response-table model, HDF5 schema + I/O (the only place that includes HDF5), interpolator.
# GSL is used privately for the 1-D Steffen (monotone) interpolation, as DESIGN.md §2 assigns it.
add_library(surrogate STATIC table.cpp table_io.cpp interpolator.cpp)
target_include_directories(surrogate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(surrogate PRIVATE chanfrac_warnings chanfrac_options chanfrac_hdf5 GSL::gsl)
