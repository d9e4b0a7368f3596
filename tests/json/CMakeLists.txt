# tests for the JSON document convention (json/document.hpp)
chanfrac_add_test(test_json_document SOURCES test_document.cpp LIBS chanfrac_json chanfrac_version)
