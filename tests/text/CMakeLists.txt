# tests for src/text
chanfrac_add_test(test_text SOURCES test_suggest.cpp test_number.cpp test_utc_time.cpp LIBS text)
