# The application libraries (one target per folder) and the chanfrac executable.
set(CHANFRAC_SRC_INCLUDE ${PROJECT_SOURCE_DIR}/src)

add_library(model STATIC model/conductivity.cpp model/mesh.cpp model/pulse.cpp model/gsl.cpp)
target_include_directories(model PUBLIC ${CHANFRAC_SRC_INCLUDE})
# Eq. 5's one home is the std-only inline header dem_engine/cell_geometry.hpp: its include path, no link.
target_include_directories(model PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(model PRIVATE chanfrac_warnings chanfrac_options GSL::gsl)

# text: "did you mean" suggestions (edit distance), the prose number formatter and the UTC timestamp, for
# the CLI and for library messages and records.
add_library(text STATIC text/suggest.cpp text/number.cpp text/utc_time.cpp)
target_include_directories(text PUBLIC ${CHANFRAC_SRC_INCLUDE})
target_link_libraries(text PRIVATE chanfrac_warnings chanfrac_options)

# The JSON document convention of every output (json/document.hpp); nlohmann-json.
add_library(chanfrac_json STATIC json/document.cpp)
target_include_directories(chanfrac_json PUBLIC ${CHANFRAC_SRC_INCLUDE})
target_link_libraries(chanfrac_json PUBLIC nlohmann_json::nlohmann_json PRIVATE chanfrac_warnings chanfrac_options chanfrac_version)

add_library(wells STATIC wells/wells.cpp wells/csv.cpp wells/field_units.cpp)
target_include_directories(wells PUBLIC ${CHANFRAC_SRC_INCLUDE})
target_link_libraries(wells PUBLIC model PRIVATE text chanfrac_warnings chanfrac_options chanfrac_json fmt::fmt)

add_library(design STATIC design/design.cpp design/nlopt.cpp design/production.cpp design/design_output.cpp
            design/companion_table.cpp design/uncertainty.cpp
            design/design_text.cpp design/recommend.cpp design/cycles.cpp design/design_well.cpp design/well_production.cpp
            design/out_units.cpp)
target_include_directories(design PUBLIC ${CHANFRAC_SRC_INCLUDE})
target_link_libraries(design PUBLIC model surrogate wells PRIVATE chanfrac_warnings chanfrac_options ${NLOPT_LIBRARIES}
                      text chanfrac_json fmt::fmt)

# calibration: fits of DEM micro-parameters to a user's lab curve (dem calibrate-proppant); the curve CSV
# uses the well reader's text layer, the fit design's NLopt wrapper.
add_library(calibration STATIC calibration/pillar_curve.cpp calibration/calibrate_proppant.cpp)
target_include_directories(calibration PUBLIC ${CHANFRAC_SRC_INCLUDE})
target_link_libraries(calibration PUBLIC dem_engine PRIVATE design wells chanfrac_warnings chanfrac_options fmt::fmt)

add_subdirectory(campaign)
add_subdirectory(report)
add_subdirectory(cli)
