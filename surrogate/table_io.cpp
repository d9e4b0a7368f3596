// HDF5 writer of the response table (the reader is table_read.cpp; these two are the only translation
// units that include HDF5). Every HDF5 exception is caught and turned into a TableError that names the
// file; HDF5's own error printing is switched off.
#include "surrogate/table_io.hpp"

#include "surrogate/table_hdf5.hpp"
#include "text/utc_time.hpp"

#include <H5Cpp.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace chanfrac::surrogate {

namespace {

namespace fs = std::filesystem;

using namespace detail;

// ---------------------------------------------------------------- writing

/// Fixed-length strings: stored in the object header, which the schema-2 file format checksums (a
/// variable-length string would live in the unchecksummed global heap).
void write_string_attr(H5::H5Object& obj, const char* name, const std::string& value) {
  const H5::StrType type(H5::PredType::C_S1, std::max<std::size_t>(value.size(), 1));
  type.setStrpad(H5T_STR_NULLPAD);
  H5::Attribute a = obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  a.write(type, value);
}

/// Every dataset is chunked with the Fletcher-32 filter last, so the checksum covers the stored bytes.
H5::DSetCreatPropList checksummed(int rank, const hsize_t* chunk, bool compress) {
  H5::DSetCreatPropList plist;
  plist.setChunk(rank, chunk);
  if (compress) {
    plist.setShuffle();
    plist.setDeflate(6);
  }
  plist.setFletcher32();
  return plist;
}

void write_units(H5::DataSet& ds, const char* units) { write_string_attr(ds, units_attr, units); }

void write_axis(H5::Group& g, const AxisSpec& spec, const std::vector<double>& v) {
  const hsize_t n = v.size();
  H5::DataSet ds =
      g.createDataSet(spec.name, H5::PredType::IEEE_F64LE, H5::DataSpace(1, &n), checksummed(1, &n, false));
  ds.write(v.data(), H5::PredType::NATIVE_DOUBLE);
  write_units(ds, spec.units);
}

void write_labels(H5::Group& g, const std::vector<Mesh>& mesh) {
  std::size_t len = 1;
  for (const Mesh& m : mesh) len = std::max(len, m.label.size() + 1);
  std::vector<char> buf(mesh.size() * len, '\0');
  for (std::size_t i = 0; i < mesh.size(); ++i)
    std::memcpy(&buf[i * len], mesh[i].label.data(), mesh[i].label.size());
  H5::StrType type(H5::PredType::C_S1, len);
  type.setStrpad(H5T_STR_NULLTERM);
  const hsize_t n = mesh.size();
  H5::DataSet ds = g.createDataSet(ax_label.name, type, H5::DataSpace(1, &n), checksummed(1, &n, false));
  ds.write(buf.data(), type);
  write_units(ds, ax_label.units);
}

/// Chunk: the trailing axes whole, leading axes cut to 1 until a chunk holds at most 32768 values.
std::vector<hsize_t> chunk_dims(const std::vector<hsize_t>& dims) {
  std::vector<hsize_t> c = dims;
  for (std::size_t i = 0; i + 1 < c.size(); ++i) {
    hsize_t prod = 1;
    for (hsize_t d : c) prod *= d;
    if (prod <= 32768) break;
    c[i] = 1;
  }
  return c;
}

void write_field(H5::Group& g, const std::string& name, const H5::PredType& file_type,
                 const H5::PredType& mem_type, const void* data, const std::vector<hsize_t>& dims,
                 const char* units) {
  const auto chunk = chunk_dims(dims);
  const int rank = static_cast<int>(dims.size());
  H5::DataSet ds = g.createDataSet(name, file_type, H5::DataSpace(rank, dims.data()),
                                   checksummed(rank, chunk.data(), true));
  ds.write(data, mem_type);
  write_units(ds, units);
}

void write_f64(H5::Group& g, const std::string& name, const std::vector<double>& v,
               const std::vector<hsize_t>& dims, const char* units) {
  write_field(g, name, H5::PredType::IEEE_F64LE, H5::PredType::NATIVE_DOUBLE, v.data(), dims, units);
}

void write_u8(H5::Group& g, const std::string& name, const std::vector<unsigned char>& v,
              const std::vector<hsize_t>& dims) {
  write_field(g, name, H5::PredType::STD_U8LE, H5::PredType::NATIVE_UINT8, v.data(), dims, "1");
}

void write_i32(H5::Group& g, const std::string& name, const std::vector<int>& v,
               const std::vector<hsize_t>& dims) {
  write_field(g, name, H5::PredType::STD_I32LE, H5::PredType::NATIVE_INT, v.data(), dims, "1");
}

std::vector<hsize_t> grid_dims(const Axes& a) {
  const auto s = a.shape();
  return {s[0], s[1], s[2], s[3], s[4]};
}

std::vector<hsize_t> with_seeds(std::vector<hsize_t> dims, std::size_t seeds) {
  dims.push_back(seeds);
  return dims;
}

/// /seeds (schema 3): the seed list and each seed's fields and state (docs/formats.md).
void write_per_seed(H5::H5File& f, const Table& t) {
  const SeedValues& p = t.per_seed;
  if (p.count() == 0) return;
  H5::Group g = f.createGroup("/seeds");
  const hsize_t n = p.count();
  H5::DataSet ds =
      g.createDataSet("seed", H5::PredType::STD_U64LE, H5::DataSpace(1, &n), checksummed(1, &n, false));
  ds.write(p.seeds.data(), H5::PredType::NATIVE_UINT64);
  write_units(ds, "1");
  const auto dims = with_seeds(grid_dims(t.axes), p.count());
  for (std::size_t i = 0; i < field_count; ++i) {
    const auto fld = static_cast<Field>(i);
    write_f64(g, field_name(fld), p.values[i], dims, field_units(fld));
  }
  write_u8(g, "state", p.state, dims);
}

/// /conventional and /conventional_seeds (schema 3, with a [conventional] plan section).
void write_conventional(H5::H5File& f, const Table& t) {
  if (!t.conventional) return;
  const ConventionalGrid& c = *t.conventional;
  H5::Group g = f.createGroup("/conventional");
  write_axis(g, ax_conventional_tau, c.axes.tau);
  const auto dims = grid_dims(c.axes);
  write_f64(g, "porosity", c.porosity, dims, "1");
  write_f64(g, "porosity_spread", c.porosity_spread, dims, "1");
  write_f64(g, "thickness", c.thickness, dims, "m");
  write_f64(g, "thickness_spread", c.thickness_spread, dims, "m");
  write_u8(g, "valid", c.valid, dims);
  write_u8(g, "closed", c.closed, dims);
  write_i32(g, "seeds", c.seeds, dims);
  if (t.per_seed.count() == 0) return;
  H5::Group gs = f.createGroup("/conventional_seeds");
  const auto sd = with_seeds(dims, t.per_seed.count());
  write_f64(gs, "porosity", c.seed_porosity, sd, "1");
  write_f64(gs, "thickness", c.seed_thickness, sd, "m");
  write_u8(gs, "state", c.seed_state, sd);
}

/// The DEM-size provenance (grain-size reading, initial pillar height): see table_io.hpp.
void write_dem_provenance(H5::Group& root, const Provenance& p) {
  write_string_attr(root, "grain_size", p.grain_size);
  H5::Attribute a =
      root.createAttribute("initial_pillar_height_m", H5::PredType::IEEE_F64LE, H5::DataSpace(H5S_SCALAR));
  a.write(H5::PredType::NATIVE_DOUBLE, &p.initial_pillar_height_m);
}

void write_contents(H5::H5File& f, const Table& t) {
  H5::Group root = f.openGroup("/");
  {
    const int version = schema_version;
    H5::Attribute a =
        root.createAttribute("schema_version", H5::PredType::STD_I32LE, H5::DataSpace(H5S_SCALAR));
    a.write(H5::PredType::NATIVE_INT, &version);
  }
  const Provenance& p = t.provenance;
  write_string_attr(root, "generator_version", p.generator_version);
  write_string_attr(root, "git_commit", p.git_commit);
  write_string_attr(root, "created_utc", p.created_utc.empty() ? text::utc_now() : p.created_utc);
  write_string_attr(root, "plan", p.plan_text);
  write_string_attr(root, "rock_model", p.rock_model);
  write_string_attr(root, "geometry", p.geometry);
  write_dem_provenance(root, p);

  const Axes& a = t.axes;
  H5::Group axes = f.createGroup("/axes");
  write_labels(axes, a.mesh);
  std::vector<double> d_min, d_max, d_ave;
  for (const Mesh& m : a.mesh) {
    d_min.push_back(m.d_min_m);
    d_max.push_back(m.d_max_m);
    d_ave.push_back(m.d_ave_m);
  }
  write_axis(axes, ax_d_min, d_min);
  write_axis(axes, ax_d_max, d_max);
  write_axis(axes, ax_d_ave, d_ave);
  write_axis(axes, ax_conc, a.concentration_kg_m2);
  write_axis(axes, ax_modulus, a.modulus_Pa);
  write_axis(axes, ax_tau, a.tau);
  write_axis(axes, ax_stress, a.stress_Pa);

  const auto dims = grid_dims(a);
  H5::Group fields = f.createGroup("/fields");
  for (std::size_t i = 0; i < field_count; ++i) {
    const auto fld = static_cast<Field>(i);
    const std::string name = field_name(fld);
    write_f64(fields, name, t.values[i], dims, field_units(fld));
    write_f64(fields, name + "_spread", t.spread[i], dims, field_units(fld));
  }
  write_u8(fields, "valid", t.valid, dims);
  write_i32(fields, "seeds", t.seeds, dims);
  std::vector<unsigned char> closed = t.closed;
  closed.resize(a.size(), 0);  // a table built without a closed mask has no closed node
  write_u8(fields, "closed", closed, dims);
  write_per_seed(f, t);
  write_conventional(f, t);
}

/// H5Ewalk2 callback: keep the most specific (first, walking upward) error description.
herr_t innermost_error(unsigned n, const H5E_error2_t* err, void* out) {
  if (n == 0 && err != nullptr && err->desc != nullptr) *static_cast<std::string*>(out) = err->desc;
  return 0;
}

}  // namespace

std::string detail::hdf5_detail(const H5::Exception& e) {
  std::string cause;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost_error, &cause);
  std::string msg = e.getFuncName();
  msg += msg.empty() ? "" : ": ";
  msg += e.getDetailMsg();
  if (!cause.empty() && cause != e.getDetailMsg()) {
    msg += ": ";
    msg += cause;
  }
  return msg;
}

void write_table(const fs::path& file, const Table& table) {
  validate_response(table);
  H5::Exception::dontPrint();
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  std::string tmp_name = ".";  // appended piecewise: GCC 12 -Wrestrict misfires on "lit" + std::string&&
  tmp_name += file.filename().string();
  tmp_name += ".tmp-";
  tmp_name += std::to_string(getpid());
  tmp_name += "-";
  tmp_name += std::to_string(stamp);
  const fs::path tmp = dir / tmp_name;
  errno = 0;
  try {
    {
      // The 1.10 file format: checksummed superblock, object headers and chunk indexes.
      H5::FileAccPropList fapl;
      fapl.setLibverBounds(H5F_LIBVER_V110, H5F_LIBVER_V110);
      H5::H5File f(tmp.string(), H5F_ACC_EXCL, H5::FileCreatPropList::DEFAULT, fapl);
      write_contents(f, table);
      f.close();
    }
    fs::rename(tmp, file);
  } catch (const H5::Exception& e) {
    const int err = errno != 0 ? errno : EIO;  // HDF5 keeps the failing call's errno
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::system_error(err, std::generic_category(),
                            file.string() + ": cannot write table: " + hdf5_detail(e));
  } catch (const fs::filesystem_error& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::system_error(e.code(), file.string() + ": cannot write table: " + e.what());
  }
}

}  // namespace chanfrac::surrogate
