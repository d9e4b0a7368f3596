// Variable-length strings in a table file are bounded before HDF5 allocates them (issue 19, the fuzz
// finding tests/fuzz/corpus/table/repro-vlen-label-2GiB.h5): a stored length over the limit is refused
// with the file, the dataset or attribute, the claimed length and the limit, and the reader's peak memory
// does not grow by the claimed size. The files are made with raw HDF5 calls, then the stored length of
// each string (the 4-byte little-endian count in front of its global-heap id) is patched in the bytes.
#include <H5Cpp.h>
#include <doctest/doctest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/scratch_dir.hpp"
#include "support/synthetic_table.hpp"
#include "surrogate/table_io.hpp"

namespace fs = std::filesystem;
using namespace chanfrac::surrogate;

namespace {

fs::path scratch(const std::string& name) { return chanfrac::testing::scratch_dir("table_io_vlen", name); }

void set_schema_1(H5::Group& root) {
  if (root.attrExists("schema_version")) root.removeAttr("schema_version");
  const int v1 = 1;
  root.createAttribute("schema_version", H5::PredType::STD_I32LE, H5::DataSpace(H5S_SCALAR))
      .write(H5::PredType::NATIVE_INT, &v1);
}

void write_vlen_attr(H5::H5Object& obj, const char* name, const std::string& value) {
  if (obj.attrExists(name)) obj.removeAttr(name);
  const H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR)).write(type, value);
}

/// A good table whose mesh labels are variable-length strings ("30/50", "20/40"), so schema 1.
fs::path vlen_label_table(const fs::path& dir) {
  const fs::path p = dir / "t.h5";
  write_table(p, chanfrac::testing::make_synthetic_table(chanfrac::testing::tiny_axes(),
                                                         chanfrac::testing::plausible_response));
  H5::H5File f(p.string(), H5F_ACC_RDWR);
  H5::Group g = f.openGroup("/axes");
  g.unlink("mesh_label");
  const H5::StrType vstr(H5::PredType::C_S1, H5T_VARIABLE);
  const char* labels[2] = {"30/50", "20/40"};
  const hsize_t n = 2;
  H5::DataSet ds = g.createDataSet("mesh_label", vstr, H5::DataSpace(1, &n));
  ds.write(labels, vstr);
  const H5::StrType units(H5::PredType::C_S1, 5);  // fixed-length: only the labels have length 5 in vlen
  ds.createAttribute("units", units, H5::DataSpace(H5S_SCALAR)).write(units, std::string("label"));
  H5::Group root = f.openGroup("/");
  set_schema_1(root);
  return p;
}

std::uint64_t le(const std::vector<char>& b, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i)
    v = v << 8 | static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)]);
  return v;
}

/// Sets the stored length of every variable-length string of length `len` to `claimed`: each is the
/// 4-byte length followed by the 8-byte address of a global heap collection ("GCOL"). Returns how many.
int patch_stored_length(const fs::path& file, std::uint32_t len, std::uint32_t claimed) {
  std::vector<char> b(fs::file_size(file));
  std::ifstream(file, std::ios::binary).read(b.data(), static_cast<std::streamsize>(b.size()));
  int patched = 0;
  for (std::size_t at = 0; at + 12 <= b.size(); ++at) {
    if (le(b, at, 4) != len) continue;
    const std::uint64_t heap = le(b, at + 4, 8);
    if (heap + 4 > b.size() || std::memcmp(&b[heap], "GCOL", 4) != 0) continue;
    for (int i = 0; i < 4; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<char>(claimed >> (8 * i));
    ++patched;
  }
  std::ofstream(file, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
  return patched;
}

/// Sets the recorded size of every global-heap object of `len` bytes to `size` (objects: 2-byte index,
/// 2-byte reference count, 4 reserved, 8-byte size, data padded to 8), and its index to `index` unless
/// that is negative. Returns how many.
int patch_heap_object_size(const fs::path& file, std::uint64_t len, std::uint64_t size, int index = -1) {
  std::vector<char> b(fs::file_size(file));
  std::ifstream(file, std::ios::binary).read(b.data(), static_cast<std::streamsize>(b.size()));
  int patched = 0;
  for (std::size_t g = 0; g + 16 <= b.size(); ++g) {
    if (std::memcmp(&b[g], "GCOL", 4) != 0) continue;
    const std::uint64_t end = g + le(b, g + 8, 8);
    for (std::uint64_t p = g + 16; p + 16 <= end && p + 16 <= b.size();) {
      const std::uint64_t idx = le(b, p, 2), n = le(b, p + 8, 8);
      if (idx == 0) break;
      if (n == len) {
        for (int i = 0; i < 8; ++i)
          b[p + 8 + static_cast<std::size_t>(i)] = static_cast<char>(size >> (8 * i));
        if (index >= 0) {
          b[p] = static_cast<char>(index);
          b[p + 1] = 0;
        }
        ++patched;
      }
      p += 16 + ((n + 7) & ~std::uint64_t{7});
    }
  }
  std::ofstream(file, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
  return patched;
}

long peak_rss_kB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

std::string refusal(const fs::path& file) {
  try {
    (void)read_table(file);
  } catch (const TableError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("mesh labels whose stored length is over the limit are refused before HDF5 allocates it") {
  H5::Exception::dontPrint();
  const fs::path dir = scratch("labels");
  const fs::path p = vlen_label_table(dir);
  REQUIRE(read_table(p).axes.mesh.at(0).label == "30/50");  // the unpatched file reads

  SUBCASE("just over the limit (HDF5 alone would read the label and accept the file)") {
    REQUIRE(patch_stored_length(p, 5, 257) == 2);
    const std::string msg = refusal(p);
    INFO(msg);
    CHECK(msg.find(p.string()) != std::string::npos);
    CHECK(msg.find("/axes/mesh_label") != std::string::npos);
    CHECK(msg.find("claims a stored length of 257 bytes, at most 256 are allowed") != std::string::npos);
  }
  SUBCASE("2^31 + 12 bytes (the fuzz finding: 4 GB resident before the fix)") {
    REQUIRE(patch_stored_length(p, 5, (1U << 31) + 12) == 2);
    const long before = peak_rss_kB();
    const std::string msg = refusal(p);
    INFO(msg);
    CHECK(msg.find(p.string()) != std::string::npos);
    CHECK(msg.find("/axes/mesh_label: variable-length label 0 claims a stored length of 2147483660 bytes") !=
          std::string::npos);
    CHECK(peak_rss_kB() - before < 64 * 1024);
  }
}

TEST_CASE("a string attribute whose stored length is over the limit is refused before it is allocated") {
  H5::Exception::dontPrint();
  const fs::path dir = scratch("attribute");
  const fs::path p = dir / "attr.h5";
  {
    // The default (earliest) file format: object headers without checksums, so the patch is read as is.
    H5::H5File f(p.string(), H5F_ACC_TRUNC);
    H5::Group root = f.openGroup("/");
    set_schema_1(root);
    write_vlen_attr(root, "generator_version", std::string(777, 'v'));
  }
  REQUIRE(patch_stored_length(p, 777, (1U << 31) + 12) == 1);
  const long before = peak_rss_kB();
  const std::string msg = refusal(p);
  INFO(msg);
  CHECK(msg.find(p.string()) != std::string::npos);
  CHECK(msg.find("attribute 'generator_version'") != std::string::npos);
  CHECK(msg.find("claims a stored length of 2147483660 bytes, at most 1048576 are allowed") !=
        std::string::npos);
  CHECK(peak_rss_kB() - before < 64 * 1024);
}

TEST_CASE(
    "a label whose heap object is larger than its stored length, or beyond its collection, is refused") {
  // HDF5 1.10.8 copies the heap object's recorded size into a buffer sized by the stored length: the fuzz
  // finding repro-vlen-heap-object-size.h5 overran it (a segmentation fault in the ci build).
  H5::Exception::dontPrint();
  const fs::path dir = scratch("heap");
  const fs::path p = vlen_label_table(dir);
  SUBCASE("one byte more than the stored length (HDF5 alone would accept the file)") {
    REQUIRE(patch_heap_object_size(p, 5, 6) == 2);
    const std::string msg = refusal(p);
    INFO(msg);
    CHECK(msg.find(p.string()) != std::string::npos);
    CHECK(msg.find("/axes/mesh_label: variable-length label 0: its global heap object") != std::string::npos);
    CHECK(msg.find("records 6 bytes for a string of 5") != std::string::npos);
  }
  SUBCASE("an empty free-space object (index 0, size 0): the walk would never end") {
    REQUIRE(patch_heap_object_size(p, 5, 0, 0) >= 1);
    const std::string msg = refusal(p);
    INFO(msg);
    CHECK(msg.find("an empty free-space object") != std::string::npos);
  }
  SUBCASE("beyond the collection (the objects after it are then missing, as HDF5 reads the collection)") {
    REQUIRE(patch_heap_object_size(p, 5, std::uint64_t{1} << 40) == 2);
    const std::string msg = refusal(p);
    INFO(msg);
    CHECK(msg.find("/axes/mesh_label: variable-length label 0: its global heap object (collection at") !=
          std::string::npos);
    const bool beyond = msg.find("records 1099511627776 bytes, beyond its collection") != std::string::npos;
    CHECK((beyond || msg.find("does not exist") != std::string::npos));
  }
}
