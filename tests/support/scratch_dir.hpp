#pragma once
// Test helper (header-only): a fresh, empty scratch folder per test case, under the system's temporary
// directory and private to this process (the pid in its name), so parallel ctest runs never share one.
//
//   #include "support/scratch_dir.hpp"
//   const auto dir = chanfrac::testing::scratch_dir("table_io", "case-name");   //
//   .../chanfrac_test_table_io_PID/case-name

#include <unistd.h>

#include <filesystem>
#include <string>

namespace chanfrac::testing {

inline std::filesystem::path scratch_dir(const std::string& suite, const std::string& name = {}) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("chanfrac_test_" + suite + "_" + std::to_string(getpid()));
  if (!name.empty()) dir /= name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace chanfrac::testing
