# tests for report (chanfrac_add_test(...) per file)
chanfrac_add_test(test_report_sobol SOURCES test_sobol.cpp LIBS report)
chanfrac_add_test(test_report SOURCES test_report.cpp LIBS report design surrogate model)
chanfrac_add_test(test_report_timing SOURCES test_report_timing.cpp LIBS report surrogate)
chanfrac_add_test(test_report_design SOURCES test_report_design.cpp LIBS report design surrogate model wells fmt::fmt)
chanfrac_add_test(test_report_wells SOURCES test_report_wells.cpp LIBS report design surrogate model wells text fmt::fmt)
# tools/compare_tables.sh (issue 17): old-vs-new table comparison on the well files
add_test(NAME test_compare_tables
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_compare_tables.sh $<TARGET_FILE:chanfrac> ${PROJECT_SOURCE_DIR})
set_tests_properties(test_compare_tables PROPERTIES LABELS "cli;report")
chanfrac_add_test(test_report_stages SOURCES test_figures_stages.cpp LIBS report)
