# dem_engine: the bonded-particle DEM library. Standard library only (OpenMP allowed).
add_library(dem_engine STATIC
  particles.cpp
  material.cpp
  material_file.cpp
  contact_law.cpp
  parallel_bond.cpp
  servo.cpp
  neighbours.cpp
  step.cpp
  walls.cpp
  world.cpp
  world_measure.cpp
  vtk.cpp)
# Specimen builders, measurements and scenarios (one line each):
target_sources(dem_engine PRIVATE specimen.cpp specimen_pack.cpp)
target_sources(dem_engine PRIVATE measure.cpp)
target_sources(dem_engine PRIVATE scenario_channel_cell.cpp channel_cell_build.cpp channel_cell_measure.cpp)
target_sources(dem_engine PRIVATE scenario_triaxial.cpp)
target_sources(dem_engine PRIVATE scenario_pillar.cpp)
target_sources(dem_engine PRIVATE resource_estimate.cpp)
target_include_directories(dem_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dem_engine PUBLIC OpenMP::OpenMP_CXX PRIVATE chanfrac_warnings chanfrac_options)
# sqrt without the errno branch (results unchanged; nothing here reads errno).
target_compile_options(dem_engine PRIVATE -fno-math-errno)
