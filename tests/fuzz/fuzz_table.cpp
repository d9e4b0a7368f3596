// libFuzzer target: the response-table reader (surrogate::read_table) on arbitrary file contents. Each input
// is written to a per-process scratch file (read_table takes a path). Refusals are surrogate::TableError;
// anything else (a crash, a sanitizer report, std::bad_alloc from an unchecked size) is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "surrogate/table_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("chanfrac_fuzz_table_" + std::to_string(::getpid()) + ".h5");
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    (void)chanfrac::surrogate::read_table(file);
  } catch (const chanfrac::surrogate::TableError&) {
  }
  return 0;
}
