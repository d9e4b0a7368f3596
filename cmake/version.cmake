# Regenerates chanfrac_version.hpp at every build (run by the chanfrac_version_header target), so the
# commit baked into tables and `chanfrac --version` is the one built, not the one configured.
# configure_file rewrites the header only when its content changes, so an unchanged commit rebuilds nothing.
# Inputs: SOURCE_DIR, TEMPLATE, OUTPUT, PROJECT_VERSION.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE CHANFRAC_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT CHANFRAC_GIT_COMMIT)
  set(CHANFRAC_GIT_COMMIT "unknown")
else()
  # Tracked code modified: say so, a table from uncommitted code is not reproducible from its commit.
  # Only code counts (the campaign rewrites tracked data: tables, store); the index is refreshed first
  # so a file whose timestamp changed but not its content (touch, copies, cache restores) is clean.
  execute_process(COMMAND git update-index -q --refresh WORKING_DIRECTORY ${SOURCE_DIR}
                  OUTPUT_QUIET ERROR_QUIET)
  execute_process(COMMAND git diff-index --quiet HEAD -- CMakeLists.txt CMakePresets.json cmake dem_engine src
                          tools tests
                  WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE dirty ERROR_QUIET)
  if(dirty)
    string(APPEND CHANFRAC_GIT_COMMIT "-dirty")
  endif()
endif()
configure_file(${TEMPLATE} ${OUTPUT} @ONLY)
