# dem_engine: the bonded-particle DEM library. Standard library only (OpenMP allowed), except FFTW3
# behind the half-space operator (half_space.cpp, the only file that includes fftw3.h; linked PRIVATE).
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
target_sources(dem_engine PRIVATE channel_cell_config.cpp config_keys.cpp scenario_config.cpp)
target_sources(dem_engine PRIVATE scenario_triaxial.cpp)
target_sources(dem_engine PRIVATE scenario_pillar.cpp)
target_sources(dem_engine PRIVATE resource_estimate.cpp)
# Rock as an elastic half-space (DESIGN.md §10, docs/rock-face.md):
target_sources(dem_engine PRIVATE half_space.cpp rock_face.cpp)
target_include_directories(dem_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dem_engine PUBLIC OpenMP::OpenMP_CXX PRIVATE chanfrac_warnings chanfrac_options PkgConfig::FFTW3)
# sqrt without the errno branch (results unchanged; nothing here reads errno).
# No contraction of a·b + c into FMAs (an x86-64-v3 build would otherwise round differently from the
# generic one, and a pair in a vector lane differently from the same pair alone; lanes.hpp).
target_compile_options(dem_engine PRIVATE -fno-math-errno -ffp-contract=off)
