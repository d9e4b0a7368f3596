# campaign: plan expansion, per-point store, local pool and MPI runners, table assembly.
# MPI is included in exactly one file (mpi_runner.cpp).
find_package(Threads REQUIRED)
add_library(campaign STATIC point.cpp plan.cpp store.cpp runner.cpp cost.cpp assemble.cpp channel_point.cpp
                     store_lock.cpp table_check.cpp)
target_include_directories(campaign PUBLIC ${CHANFRAC_SRC_INCLUDE})
target_link_libraries(campaign PUBLIC surrogate model dem_engine Threads::Threads
                      PRIVATE chanfrac_warnings chanfrac_options chanfrac_version fmt::fmt tomlplusplus::tomlplusplus)
if(CHANFRAC_WITH_MPI)
  target_sources(campaign PRIVATE mpi_runner.cpp)
  target_link_libraries(campaign PRIVATE MPI::MPI_C)
  target_compile_definitions(campaign PUBLIC CHANFRAC_HAVE_MPI=1)
endif()
