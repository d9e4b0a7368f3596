#pragma once
// --help and --version of the benchmark drivers in tools/ (they take a few plain flags, no CLI11).
#include <cstdio>
#include <cstring>

#include "chanfrac_version.hpp"

namespace chanfrac::tools {

/// True (after printing) when argv asks for --help/-h or --version: the caller exits 0 without running.
inline bool help_or_version(int argc, char** argv, const char* name, const char* usage) {
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--help") == 0 || std::strcmp(argv[a], "-h") == 0) {
      std::printf("%s", usage);
      return true;
    }
    if (std::strcmp(argv[a], "--version") == 0) {
      std::printf("%s (chanfrac %s, %s)\n", name, chanfrac::version, chanfrac::git_commit);
      return true;
    }
  }
  return false;
}

}  // namespace chanfrac::tools
