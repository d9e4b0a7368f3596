# report: the design report (per-well summary, comparison with the paper, figures through gnuplot, CSV beside each, one HTML page).
add_library(report STATIC report.cpp figure.cpp figures_stress.cpp figures_tau.cpp figures_api.cpp figures_stages.cpp wells_summary.cpp tornado_wells.cpp paper_diff.cpp sensitivity.cpp html.cpp sobol.cpp plot.cpp)
target_include_directories(report PUBLIC ${CHANFRAC_SRC_INCLUDE})
target_link_libraries(report PUBLIC design PRIVATE chanfrac_warnings chanfrac_options fmt::fmt Eigen3::Eigen)
