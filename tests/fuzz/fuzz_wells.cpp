// libFuzzer target: the well CSV reader (wells::parse_wells, the function read_wells runs on a file's text).
// Any input may be refused with std::runtime_error; anything else (a crash, a sanitizer report, another
// exception type) is a bug.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "wells/wells.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)chanfrac::wells::parse_wells(text, "fuzz.csv");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
