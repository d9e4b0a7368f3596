// Replays a fuzz corpus through a fuzz target's LLVMFuzzerTestOneInput with the normal compiler (no
// libFuzzer): `fuzz_replay_X DIR...` runs every file under each DIR once and fails on the first crash or
// unexpected exception (the target itself lets only the expected refusals pass). ctest runs this on the
// committed corpus (tests/fuzz/corpus/X), so every reproducer stays fixed everywhere.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  std::size_t n = 0;
  for (int i = 1; i < argc; ++i) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(argv[i])) {
      if (!e.is_regular_file()) continue;
      std::ifstream in(e.path(), std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      try {
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      } catch (const std::exception& ex) {
        std::fprintf(stderr, "%s: unexpected exception: %s\n", e.path().c_str(), ex.what());
        return 1;
      }
      ++n;
    }
  }
  std::printf("replayed %zu inputs\n", n);
  return n > 0 ? 0 : 1;
}
