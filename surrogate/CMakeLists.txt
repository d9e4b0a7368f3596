# surrogate: response-table model, HDF5 schema + I/O (the only place that includes HDF5), interpolator.
# The interpolator evaluates Steffen's monotone cubic (the scheme of GSL's gsl_interp_steffen) on local
# 4-node windows without allocating; GSL's own spline is the reference in tests/surrogate. Calling GSL
# per 1-D evaluation would cost ~170 ns (alloc + init + eval) × ~190 evaluations per 5-D query.
add_library(surrogate STATIC table.cpp table_io.cpp table_read.cpp table_io_vlen.cpp interpolator.cpp table_info.cpp)
target_include_directories(surrogate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(surrogate PRIVATE chanfrac_warnings chanfrac_options chanfrac_hdf5 chanfrac_json text)
