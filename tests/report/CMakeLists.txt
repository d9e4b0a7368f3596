# tests for report (chanfrac_add_test(...) per file)
chanfrac_add_test(test_report_sobol SOURCES test_sobol.cpp LIBS report)
chanfrac_add_test(test_report SOURCES test_report.cpp LIBS report design surrogate model)
chanfrac_add_test(test_report_timing SOURCES test_report_timing.cpp LIBS report surrogate)
