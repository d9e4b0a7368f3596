# tests for surrogate (chanfrac_add_test(...) per file). The I/O test edits files with raw HDF5 calls to
# make each kind of bad table; the interpolator test uses GSL's Steffen spline as the reference.
chanfrac_add_test(test_surrogate_table SOURCES test_table.cpp LIBS surrogate)
chanfrac_add_test(test_surrogate_table_io SOURCES test_table_io.cpp LIBS surrogate chanfrac_hdf5)
chanfrac_add_test(test_surrogate_interpolator SOURCES test_interpolator.cpp LIBS surrogate GSL::gsl)
chanfrac_add_test(test_surrogate_table_info SOURCES test_table_info.cpp LIBS surrogate nlohmann_json::nlohmann_json)
chanfrac_add_test(test_surrogate_table_provenance SOURCES test_table_provenance.cpp LIBS surrogate chanfrac_hdf5)
chanfrac_add_test(test_surrogate_table_io_vlen SOURCES test_table_io_vlen.cpp LIBS surrogate chanfrac_hdf5)
