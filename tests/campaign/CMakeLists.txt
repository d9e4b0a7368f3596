# Campaign tests. The point runners here are test-only fakes (fake_runner.hpp); campaign_driver runs the
# campaign library with one so that tests can kill, resume and mpirun a real campaign process.
add_library(campaign_fake STATIC fake_runner.cpp)
target_link_libraries(campaign_fake PUBLIC campaign PRIVATE chanfrac_warnings chanfrac_options)

add_executable(campaign_driver campaign_driver.cpp)
target_link_libraries(campaign_driver PRIVATE campaign_fake campaign chanfrac_warnings chanfrac_options)
if(CHANFRAC_WITH_MPI)
  target_link_libraries(campaign_driver PRIVATE campaign_mpi)
  target_compile_definitions(campaign_driver PRIVATE CHANFRAC_HAVE_MPI=1)
endif()

chanfrac_add_test(test_campaign SOURCES test_plan.cpp test_store.cpp test_runner.cpp test_resume.cpp test_channel_point.cpp test_cost.cpp
                  test_cost_particles.cpp
                  test_store_lock.cpp test_table_check.cpp test_resources.cpp test_cell_config.cpp
                  test_node_state.cpp test_stage_range.cpp test_schema3.cpp
                  LIBS campaign campaign_fake model surrogate)
target_compile_definitions(test_campaign PRIVATE CAMPAIGN_DRIVER="$<TARGET_FILE:campaign_driver>"
                           CAMPAIGN_MPIRUN="${MPIEXEC_EXECUTABLE}")
add_dependencies(test_campaign campaign_driver)
chanfrac_whole_stack_test(test_campaign)
if(CHANFRAC_WITH_MPI)
  target_compile_definitions(test_campaign PRIVATE CHANFRAC_HAVE_MPI=1)
endif()

# The paper's qualitative findings on the shipped table data/tables/default-grid.h5 (reads it; < 1 s).
chanfrac_add_test(test_shipped_table SOURCES test_shipped_table.cpp LIBS campaign surrogate model fmt::fmt LABELS "campaign;table")
