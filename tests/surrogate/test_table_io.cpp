// HDF5 table I/O: exact round trip, storage layout (chunked, compressed, units), atomic write, and one
// refusal per class of bad file. Bad files are made by editing a good file with raw HDF5 calls.
#include <H5Cpp.h>
#include <doctest/doctest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <system_error>
#include <vector>

#include "support/scratch_dir.hpp"
#include "support/synthetic_table.hpp"
#include "surrogate/table_io.hpp"

namespace fs = std::filesystem;
using namespace chanfrac::surrogate;

namespace {

fs::path scratch(const std::string& name) { return chanfrac::testing::scratch_dir("table_io", name); }

/// A table with every kind of content: invalid nodes, spreads, varied seeds, multi-line provenance.
Table sample_table() {
  Table t = chanfrac::testing::make_synthetic_table(chanfrac::testing::tiny_axes(),
                                                    chanfrac::testing::plausible_response,
                                                    [](const Mesh& m, double, double, double tau, double s) {
                                                      return !(m.label == "20/40" && tau > 2.0 && s > 50e6);
                                                    });
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t k = 0; k < t.axes.size(); ++k) {
    if (!t.valid[k]) continue;
    t.seeds[k] = 1 + static_cast<int>(k % 3);
    for (std::size_t f = 0; f < field_count; ++f)
      t.spread[f][k] = t.seeds[k] > 1 ? 0.05 * u(rng) * t.values[f][k] : 0.0;
  }
  t.provenance = Provenance{.generator_version = "0.1.0",
                            .git_commit = "abcdef123456",
                            .created_utc = "2026-12-12T06:00:00Z",
                            .plan_text = "[axes]\ntau = [0.3, 1.0, 2.5]\n# σ in MPa, \"quoted\"\n",
                            .rock_model = "BCC bonded, R = 0.5 mm",
                            .geometry = "periodic square cell, r = 5 mm, h0 = 6 mm"};
  return t;
}

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

/// Expect read_table to refuse `file` with a message containing the file name and every `parts`.
void check_refused(const fs::path& file, std::initializer_list<const char*> parts) {
  try {
    (void)read_table(file);
    FAIL("read_table accepted a bad file: " << file);
  } catch (const TableError& e) {
    const std::string msg = e.what();
    INFO(msg);
    CHECK(msg.find(file.string()) != std::string::npos);
    for (const char* p : parts) CHECK(msg.find(p) != std::string::npos);
  }
}

/// Write a good table to dir/name and return its path.
fs::path good_file(const fs::path& dir, const std::string& name = "t.h5") {
  const fs::path p = dir / name;
  write_table(p, sample_table());
  return p;
}

/// Creation properties of a schema-2 dataset (chunked, Fletcher-32), so an edited file keeps its checksums.
H5::DSetCreatPropList checksummed(int rank, const hsize_t* dims) {
  H5::DSetCreatPropList pl;
  std::vector<hsize_t> chunk(dims, dims + rank);
  for (auto& c : chunk) c = std::min<hsize_t>(c, 1024);
  pl.setChunk(rank, chunk.data());
  pl.setFletcher32();
  return pl;
}

void replace_string_attr(H5::H5Object& obj, const char* name, const std::string& value) {
  if (obj.attrExists(name)) obj.removeAttr(name);
  const H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR)).write(type, value);
}

}  // namespace

TEST_CASE("round trip keeps every field, spread, mask, seed, axis and attribute exactly") {
  const fs::path dir = scratch("roundtrip");
  const Table in = sample_table();
  const fs::path file = dir / "table.h5";
  write_table(file, in);
  const Table out = read_table(file);

  REQUIRE(out.axes.shape() == in.axes.shape());
  for (std::size_t i = 0; i < in.axes.mesh.size(); ++i) {
    CHECK(out.axes.mesh[i].label == in.axes.mesh[i].label);
    CHECK(out.axes.mesh[i].d_min_m == in.axes.mesh[i].d_min_m);
    CHECK(out.axes.mesh[i].d_max_m == in.axes.mesh[i].d_max_m);
    CHECK(out.axes.mesh[i].d_ave_m == in.axes.mesh[i].d_ave_m);
  }
  CHECK(out.axes.concentration_kg_m2 == in.axes.concentration_kg_m2);
  CHECK(out.axes.modulus_Pa == in.axes.modulus_Pa);
  CHECK(out.axes.tau == in.axes.tau);
  CHECK(out.axes.stress_Pa == in.axes.stress_Pa);
  std::size_t mismatches = 0;
  for (std::size_t f = 0; f < field_count; ++f)
    for (std::size_t k = 0; k < in.axes.size(); ++k)
      mismatches +=
          (same(out.values[f][k], in.values[f][k]) && same(out.spread[f][k], in.spread[f][k])) ? 0 : 1;
  CHECK(mismatches == 0);
  CHECK(out.valid == in.valid);
  CHECK(out.seeds == in.seeds);
  CHECK(out.provenance.generator_version == in.provenance.generator_version);
  CHECK(out.provenance.git_commit == in.provenance.git_commit);
  CHECK(out.provenance.created_utc == in.provenance.created_utc);
  CHECK(out.provenance.plan_text == in.provenance.plan_text);
  CHECK(out.provenance.rock_model == in.provenance.rock_model);
  CHECK(out.provenance.geometry == in.provenance.geometry);

  // The write left no temporary file behind, and overwriting an existing table works.
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 1);
  Table changed = in;
  changed.at(Field::porosity, 0) = 0.123;
  write_table(file, changed);
  CHECK(read_table(file).at(Field::porosity, 0) == 0.123);
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 1);

  // An empty creation time is stamped at write time (ISO 8601, UTC).
  changed.provenance.created_utc.clear();
  write_table(file, changed);
  const std::string stamp = read_table(file).provenance.created_utc;
  CHECK(stamp.size() == 20);
  CHECK(stamp[4] == '-');
  CHECK(stamp[10] == 'T');
  CHECK(stamp.back() == 'Z');
}

TEST_CASE("file layout: chunked + deflated 5-D fields with units, 1-D axes with units, root attributes") {
  const fs::path dir = scratch("layout");
  const fs::path file = good_file(dir);
  H5::Exception::dontPrint();
  H5::H5File f(file.string(), H5F_ACC_RDONLY);
  const H5::Group root = f.openGroup("/");
  for (const char* a :
       {"schema_version", "generator_version", "git_commit", "created_utc", "plan", "rock_model", "geometry"})
    CHECK_MESSAGE(root.attrExists(a), a);
  for (const std::string name : {"porosity", "porosity_spread", "channel_aperture", "valid", "seeds"}) {
    H5::DataSet ds = f.openDataSet("/fields/" + name);
    CHECK(ds.getSpace().getSimpleExtentNdims() == 5);
    const H5::DSetCreatPropList pl = ds.getCreatePlist();
    CHECK(pl.getLayout() == H5D_CHUNKED);
    bool deflate = false;
    for (int i = 0; i < pl.getNfilters(); ++i) {
      unsigned flags = 0, cd[8];
      std::size_t n_cd = 8;
      char fname[64];
      unsigned config = 0;
      deflate =
          deflate || pl.getFilter(i, flags, n_cd, cd, sizeof fname, fname, config) == H5Z_FILTER_DEFLATE;
    }
    CHECK_MESSAGE(deflate, name);
    CHECK(ds.attrExists("units"));
  }
  std::string units;
  {
    const H5::Attribute a = f.openDataSet("/fields/channel_aperture").openAttribute("units");
    a.read(a.getStrType(), units);
  }
  CHECK(units == "m");
  for (const char* ax : {"mesh_label", "mesh_d_min", "mesh_d_max", "mesh_d_ave", "concentration", "modulus",
                         "tau", "stress"}) {
    H5::DataSet ds = f.openDataSet(std::string("/axes/") + ax);
    CHECK(ds.getSpace().getSimpleExtentNdims() == 1);
    CHECK_MESSAGE(ds.attrExists("units"), ax);
  }
  {
    const H5::Attribute a = f.openDataSet("/axes/stress").openAttribute("units");
    a.read(a.getStrType(), units);
  }
  CHECK(units == "Pa");
}

TEST_CASE("mesh labels stored as variable-length strings (as h5py writes them) are read too") {
  const fs::path dir = scratch("vlen_labels");
  const fs::path p = good_file(dir);
  H5::Exception::dontPrint();
  {
    H5::H5File f(p.string(), H5F_ACC_RDWR);
    H5::Group g = f.openGroup("/axes");
    g.unlink("mesh_label");
    const H5::StrType vstr(H5::PredType::C_S1, H5T_VARIABLE);
    const char* labels[2] = {"30/50", "20/40"};
    const hsize_t n = 2;
    // HDF5 filters (the checksum) cannot apply to variable-length strings: such a file is schema 1.
    H5::DataSet ds = g.createDataSet("mesh_label", vstr, H5::DataSpace(1, &n));
    ds.write(labels, vstr);
    replace_string_attr(ds, "units", "label");
    H5::Group root = f.openGroup("/");
    root.removeAttr("schema_version");
    const int v1 = 1;
    root.createAttribute("schema_version", H5::PredType::STD_I32LE, H5::DataSpace(H5S_SCALAR))
        .write(H5::PredType::NATIVE_INT, &v1);
  }
  const Table t = read_table(p);
  REQUIRE(t.axes.mesh.size() == 2);
  CHECK(t.axes.mesh[0].label == "30/50");
  CHECK(t.axes.mesh[1].label == "20/40");
}

TEST_CASE("refusals name the file and the problem") {
  const fs::path dir = scratch("refusals");
  H5::Exception::dontPrint();

  SUBCASE("missing file") { check_refused(dir / "absent.h5", {"no such file"}); }
  SUBCASE("text file renamed .h5") {
    const fs::path p = dir / "notes.h5";
    std::ofstream(p) << "porosity,aperture\n0.3,1.0\n";
    check_refused(p, {"not an HDF5 file"});
  }
  SUBCASE("truncated file") {
    const fs::path src = good_file(dir);
    std::ifstream in(src, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const fs::path p = dir / "truncated.h5";
    std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
    check_refused(p, {"corrupt"});
  }
  SUBCASE("wrong schema version") {
    const fs::path p = good_file(dir);
    {
      H5::H5File f(p.string(), H5F_ACC_RDWR);
      H5::Group root = f.openGroup("/");
      root.removeAttr("schema_version");
      const int v = schema_version + 1;
      root.createAttribute("schema_version", H5::PredType::STD_I32LE, H5::DataSpace(H5S_SCALAR))
          .write(H5::PredType::NATIVE_INT, &v);
    }
    check_refused(p, {"schema_version", std::to_string(schema_version + 1).c_str()});
  }
  SUBCASE("not a chanfrac table (no schema_version)") {
    const fs::path p = dir / "other.h5";
    { H5::H5File f(p.string(), H5F_ACC_TRUNC); }
    check_refused(p, {"schema_version", "missing"});
  }
  SUBCASE("missing provenance attribute") {
    const fs::path p = good_file(dir);
    { H5::H5File(p.string(), H5F_ACC_RDWR).openGroup("/").removeAttr("plan"); }
    check_refused(p, {"'plan'", "missing"});
  }
  SUBCASE("missing units attribute on an axis") {
    const fs::path p = good_file(dir);
    { H5::H5File(p.string(), H5F_ACC_RDWR).openDataSet("/axes/stress").removeAttr("units"); }
    check_refused(p, {"/axes/stress", "units", "missing"});
  }
  SUBCASE("wrong units on a field") {
    const fs::path p = good_file(dir);
    {
      H5::H5File f(p.string(), H5F_ACC_RDWR);
      H5::DataSet ds = f.openDataSet("/fields/channel_aperture");
      replace_string_attr(ds, "units", "mm");
    }
    check_refused(p, {"/fields/channel_aperture", "'mm'", "'m'"});
  }
  SUBCASE("field shape does not match the axes") {
    const fs::path p = good_file(dir);
    {
      H5::H5File f(p.string(), H5F_ACC_RDWR);
      H5::Group g = f.openGroup("/fields");
      g.unlink("porosity");
      const hsize_t dims[5] = {2, 2, 2, 4, 3};  // τ and σ swapped
      std::vector<double> v(2 * 2 * 2 * 4 * 3, 0.3);
      H5::DataSet ds =
          g.createDataSet("porosity", H5::PredType::IEEE_F64LE, H5::DataSpace(5, dims), checksummed(5, dims));
      ds.write(v.data(), H5::PredType::NATIVE_DOUBLE);
      replace_string_attr(ds, "units", "1");
    }
    check_refused(p, {"/fields/porosity", "shape", "[2, 2, 2, 4, 3]", "[2, 2, 2, 3, 4]"});
  }
  SUBCASE("missing field dataset") {
    const fs::path p = good_file(dir);
    { H5::H5File(p.string(), H5F_ACC_RDWR).openGroup("/fields").unlink("seeds"); }
    check_refused(p, {"/fields/seeds", "missing"});
  }
  SUBCASE("axis not strictly increasing") {
    const fs::path p = good_file(dir);
    {
      H5::H5File f(p.string(), H5F_ACC_RDWR);
      const double tau[3] = {0.3, 2.5, 1.0};
      f.openDataSet("/axes/tau").write(tau, H5::PredType::NATIVE_DOUBLE);
    }
    check_refused(p, {"/axes/tau", "strictly increasing", "index 2"});
  }
  SUBCASE("NaN at a valid node") {
    const fs::path p = good_file(dir);
    {
      H5::H5File f(p.string(), H5F_ACC_RDWR);
      H5::DataSet ds = f.openDataSet("/fields/porosity");
      std::vector<double> v(2 * 2 * 2 * 3 * 4);
      ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
      v[5] = std::nan("");  // node [0, 0, 0, 1, 1]: valid in the sample
      ds.write(v.data(), H5::PredType::NATIVE_DOUBLE);
    }
    check_refused(p, {"/fields/porosity", "non-finite", "[0, 0, 0, 1, 1]"});
  }
  SUBCASE("NaN at an invalid node is fine") {
    const Table t = sample_table();
    std::size_t invalid = 0;
    for (auto v : t.valid) invalid += v ? 0u : 1u;
    REQUIRE(invalid > 0);
    const Table back = read_table(good_file(dir));
    CHECK(back.valid == t.valid);
  }
}

TEST_CASE("write refuses an inconsistent table and an unwritable place, leaving no file") {
  const fs::path dir = scratch("write_refusal");
  Table t = sample_table();
  t.axes.stress_Pa[2] = t.axes.stress_Pa[1];
  CHECK_THROWS_AS(write_table(dir / "bad.h5", t), std::invalid_argument);
  CHECK_FALSE(fs::exists(dir / "bad.h5"));
  CHECK_THROWS_AS(write_table(dir / "no_such_dir" / "t.h5", sample_table()), std::system_error);
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 0);
}

namespace {

/// Overwrite node `k` of /fields/<name> (double, or int32 for seeds) in place through HDF5.
void set_node(const fs::path& file, const std::string& name, std::size_t k, double value) {
  H5::H5File f(file.string(), H5F_ACC_RDWR);
  H5::DataSet ds = f.openDataSet("/fields/" + name);
  const auto n = static_cast<std::size_t>(ds.getSpace().getSimpleExtentNpoints());
  if (name == "seeds") {
    std::vector<int> v(n);
    ds.read(v.data(), H5::PredType::NATIVE_INT);
    v[k] = static_cast<int>(value);
    ds.write(v.data(), H5::PredType::NATIVE_INT);
  } else {
    std::vector<double> v(n);
    ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
    v[k] = value;
    ds.write(v.data(), H5::PredType::NATIVE_DOUBLE);
  }
}

/// File offset and size of a dataset's stored bytes (contiguous, or its first chunk).
std::pair<haddr_t, hsize_t> stored_bytes(const fs::path& file, const std::string& dataset) {
  H5::H5File f(file.string(), H5F_ACC_RDONLY);
  H5::DataSet ds = f.openDataSet(dataset);
  const hid_t id = ds.getId();
  if (ds.getCreatePlist().getLayout() == H5D_CONTIGUOUS) return {H5Dget_offset(id), H5Dget_storage_size(id)};
  const hid_t space = H5Dget_space(id);
  hsize_t offset[5]{};
  unsigned mask = 0;
  haddr_t addr = 0;
  hsize_t size = 0;
  H5Dget_chunk_info(id, space, 0, offset, &mask, &addr, &size);
  H5Sclose(space);
  return {addr, size};
}

void flip_bit(const fs::path& file, std::uint64_t byte, int bit) {
  std::fstream io(file, std::ios::in | std::ios::out | std::ios::binary);
  io.seekg(static_cast<std::streamoff>(byte));
  char c = 0;
  io.read(&c, 1);
  c = static_cast<char>(c ^ (1 << bit));
  io.seekp(static_cast<std::streamoff>(byte));
  io.write(&c, 1);
}

bool same_table(const Table& a, const Table& b) {
  if (a.axes.shape() != b.axes.shape()) return false;
  for (std::size_t i = 0; i < a.axes.mesh.size(); ++i) {
    const Mesh &x = a.axes.mesh[i], &y = b.axes.mesh[i];
    if (x.label != y.label || x.d_min_m != y.d_min_m || x.d_max_m != y.d_max_m || x.d_ave_m != y.d_ave_m)
      return false;
  }
  if (a.axes.concentration_kg_m2 != b.axes.concentration_kg_m2 || a.axes.modulus_Pa != b.axes.modulus_Pa ||
      a.axes.tau != b.axes.tau || a.axes.stress_Pa != b.axes.stress_Pa || a.valid != b.valid ||
      a.seeds != b.seeds)
    return false;
  for (std::size_t f = 0; f < field_count; ++f)
    for (std::size_t k = 0; k < a.axes.size(); ++k)
      if (!same(a.values[f][k], b.values[f][k]) || !same(a.spread[f][k], b.spread[f][k])) return false;
  return a.provenance.plan_text == b.provenance.plan_text;
}

}  // namespace

// Issue 19 item 1: the reader checked finiteness only, so a valid node holding porosity 1 moved every
// design. Each value below is impossible for the quantity; the reader names the dataset, node and value.
TEST_CASE("impossible values at a valid node are refused with the node and the value") {
  const fs::path dir = scratch("impossible");
  H5::Exception::dontPrint();
  REQUIRE(sample_table().valid[5] == 1);  // node [0, 0, 0, 1, 1]
  struct Case {
    const char* dataset;
    double value;
    const char* shown;
  };
  for (const Case& c :
       {Case{"porosity", 1.0, "= 1 "}, Case{"porosity", 0.0, "= 0 "}, Case{"porosity", -0.2, "= -0.2"},
        Case{"channel_aperture", 0.0, "= 0 "}, Case{"channel_aperture", -0.0, "= -0 "},
        Case{"pillar_height", -1e-3, "= -0.001"}, Case{"pillar_aperture", -1e-3, "= -0.001"},
        Case{"pillar_radius", -5e-3, "= -0.005"}, Case{"tensile_failures", -1.0, "= -1"},
        Case{"initial_bonds", -3.0, "= -3"}, Case{"porosity_spread", -0.01, "= -0.01"},
        Case{"shear_failures_spread", -1.0, "= -1"}, Case{"seeds", 0.0, "= 0 "}}) {
    CAPTURE(c.dataset);
    CAPTURE(c.value);
    const fs::path p = good_file(dir);
    set_node(p, c.dataset, 5, c.value);
    check_refused(p, {c.dataset, "[0, 0, 0, 1, 1]", c.shown, "allowed"});
  }
}

// Issue 19 item 2: axes were unfiltered contiguous datasets, so bit flips in them changed answers
// silently. Every dataset now carries a checksum: a flipped bit in any dataset's stored bytes is refused
// (or, if it hits bytes that carry no content, the table reads back identical).
TEST_CASE("a flipped bit in any dataset's stored bytes never changes what is read") {
  const fs::path dir = scratch("bitflip");
  H5::Exception::dontPrint();
  const fs::path master = good_file(dir, "master.h5");
  const Table original = read_table(master);
  std::vector<std::string> datasets;
  for (const char* ax :
       {"mesh_label", "mesh_d_min", "mesh_d_max", "mesh_d_ave", "concentration", "modulus", "tau", "stress"})
    datasets.push_back(std::string("/axes/") + ax);
  for (const std::string f : {"porosity", "channel_aperture_spread", "valid", "seeds"})
    datasets.push_back("/fields/" + f);
  std::mt19937 rng(7);
  int refused = 0, silent = 0;
  for (const std::string& ds : datasets) {
    const auto [addr, size] = stored_bytes(master, ds);
    REQUIRE(size > 0);
    for (int trial = 0; trial < 3; ++trial) {
      const fs::path p = dir / "flipped.h5";
      fs::copy_file(master, p, fs::copy_options::overwrite_existing);
      flip_bit(p, addr + rng() % size, static_cast<int>(rng() % 8));
      try {
        const Table t = read_table(p);
        if (!same_table(t, original)) {
          ++silent;
          MESSAGE("silent change after a flip in " << ds);
        }
      } catch (const TableError&) {
        ++refused;
      }
    }
  }
  CHECK(silent == 0);
  CHECK(refused > 0);
}

TEST_CASE("schema 2 tables carry a Fletcher-32 checksum on every dataset; one without is refused") {
  const fs::path dir = scratch("checksum_rule");
  H5::Exception::dontPrint();
  const fs::path p = good_file(dir);
  CHECK(read_table(p).provenance.schema_version == schema_version);
  {
    H5::H5File f(p.string(), H5F_ACC_RDWR);
    H5::Group g = f.openGroup("/axes");
    g.unlink("tau");
    const double tau[3] = {0.3, 1.0, 2.5};
    const hsize_t n = 3;
    H5::DataSet ds = g.createDataSet("tau", H5::PredType::IEEE_F64LE, H5::DataSpace(1, &n));
    ds.write(tau, H5::PredType::NATIVE_DOUBLE);
    replace_string_attr(ds, "units", "1");
  }
  check_refused(p, {"/axes/tau", "checksum"});
}

TEST_CASE("a schema 1 table (the shipped ones) is read without the checksum check and says so") {
  const fs::path shipped = fs::path(CHANFRAC_SOURCE_DIR) / "data/tables/default.h5";
  const Table t = read_table(shipped);
  CHECK(t.provenance.schema_version >= 1);
  if (t.provenance.schema_version == 1) CHECK_FALSE(t.provenance.checksummed);
  const fs::path dir = scratch("schema1");
  const Table back = read_table(good_file(dir));
  CHECK(back.provenance.checksummed);
}

// Issue 19 item 4: a small file declaring a 10^9-entry axis made the reader allocate 7.6 GB first.
TEST_CASE("lengths and shapes are checked before anything is allocated") {
  const fs::path dir = scratch("huge_axis");
  H5::Exception::dontPrint();
  const fs::path p = good_file(dir);
  {
    H5::H5File f(p.string(), H5F_ACC_RDWR);
    H5::Group g = f.openGroup("/axes");
    g.unlink("stress");
    const hsize_t n = 1000000000;  // chunks are allocated when written: the file stays small
    H5::DataSet ds =
        g.createDataSet("stress", H5::PredType::IEEE_F64LE, H5::DataSpace(1, &n), checksummed(1, &n));
    replace_string_attr(ds, "units", "Pa");
  }
  CHECK(fs::file_size(p) < 1000000);
  check_refused(p, {"/axes/stress", "1000000000 entries", "at most"});
}
