# campaign: plan expansion, per-point store, local thread-pool runner, table assembly (no MPI).
find_package(Threads REQUIRED)
add_library(campaign STATIC point.cpp plan.cpp plan_parse.cpp store.cpp runner.cpp cost.cpp assemble.cpp
                     assemble_trim.cpp assemble_write.cpp channel_point.cpp store_lock.cpp table_check.cpp
                     cell_config.cpp node_state.cpp stage_range.cpp)
target_include_directories(campaign PUBLIC ${CHANFRAC_SRC_INCLUDE})
target_link_libraries(campaign PUBLIC surrogate model dem_engine Threads::Threads
                      PRIVATE chanfrac_warnings chanfrac_options chanfrac_version text fmt::fmt tomlplusplus::tomlplusplus)

# campaign_mpi: the same campaign across MPI ranks, on top of campaign. MPI is included in exactly one file
# (mpi_runner.cpp) and linked only by chanfrac-mpi-campaign and the tests' driver, never by chanfrac.
if(CHANFRAC_WITH_MPI)
  add_library(campaign_mpi STATIC mpi_runner.cpp)
  target_link_libraries(campaign_mpi PUBLIC campaign PRIVATE MPI::MPI_C chanfrac_warnings chanfrac_options fmt::fmt)
endif()
