# The application libraries (one target per folder) and the chanfrac executable.
set(CHANFRAC_SRC_INCLUDE ${PROJECT_SOURCE_DIR}/src)

add_library(model STATIC model/conductivity.cpp model/mesh.cpp model/pulse.cpp model/gsl.cpp)
target_include_directories(model PUBLIC ${CHANFRAC_SRC_INCLUDE})
target_link_libraries(model PRIVATE chanfrac_warnings chanfrac_options GSL::gsl)

# text: "did you mean" suggestions (edit distance) for the CLI and for library messages.
add_library(text STATIC text/suggest.cpp)
target_include_directories(text PUBLIC ${CHANFRAC_SRC_INCLUDE})
target_link_libraries(text PRIVATE chanfrac_warnings chanfrac_options)

add_library(wells STATIC wells/wells.cpp)
target_include_directories(wells PUBLIC ${CHANFRAC_SRC_INCLUDE})
target_link_libraries(wells PUBLIC model PRIVATE text chanfrac_warnings chanfrac_options)

add_library(design STATIC design/design.cpp design/nlopt.cpp design/production.cpp)
target_include_directories(design PUBLIC ${CHANFRAC_SRC_INCLUDE})
target_link_libraries(design PUBLIC model surrogate wells PRIVATE chanfrac_warnings chanfrac_options ${NLOPT_LIBRARIES})

add_subdirectory(campaign)
add_subdirectory(report)
add_subdirectory(cli)
