// HDF5 reader of the response table (table_io.hpp). Every size is checked on the declared extents
// before anything is allocated (table_hdf5.hpp limits); schema 2 files must carry the Fletcher-32
// filter on every dataset, and HDF5 verifies it on every read; the values are then checked by
// validate_response() (every valid node inside its field's allowed range).
#include <H5Cpp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <exception>
#include <fstream>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "surrogate/table_hdf5.hpp"
#include "surrogate/table_io.hpp"
#include "surrogate/table_io_vlen.hpp"

namespace chanfrac::surrogate {

namespace {

namespace fs = std::filesystem;
using namespace detail;

H5::StrType vlen_string() { return H5::StrType(H5::PredType::C_S1, H5T_VARIABLE); }

bool has_fletcher32(const H5::DataSet& ds) {
  const H5::DSetCreatPropList pl = ds.getCreatePlist();
  for (int i = 0; i < pl.getNfilters(); ++i) {
    unsigned flags = 0, cd[8];
    std::size_t n_cd = 8;
    char name[64];
    unsigned config = 0;
    if (pl.getFilter(i, flags, n_cd, cd, sizeof name, name, config) == H5Z_FILTER_FLETCHER32) return true;
  }
  return false;
}

/// Reader state: the file name for messages, the object currently being read, and whether every
/// dataset must carry a checksum (schema 2).
class Reader {
 public:
  explicit Reader(fs::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw TableError(file_.string() + ": " + where_ + (where_.empty() ? "" : ": ") + what);
  }
  void at(std::string where) { where_ = std::move(where); }

  /// Runs `read` with variable-length strings bounded by `max_bytes` before HDF5 allocates them
  /// (table_io_vlen.hpp); a string over the bound is refused with its stored length and the bound.
  template <class Read>
  void bounded(std::size_t max_bytes, const std::string& what, Read read) {
    const VlenStringLimit limit(max_bytes, heap_ ? &*heap_ : nullptr);
    try {
      read();
    } catch (const H5::Exception&) {
      if (limit.claimed() == 0 && limit.problem().empty()) throw;
      if (!limit.problem().empty())
        fail(what + " " + std::to_string(limit.element()) + ": " + limit.problem() +
             " (the file is corrupt)");
      fail(what + " " + std::to_string(limit.element()) + " claims a stored length of " +
           std::to_string(limit.claimed()) + " bytes, at most " + std::to_string(max_bytes) +
           " are allowed (the file is corrupt)");
    }
  }
  /// The open file's global heap, for the strings' heap-object check (VlenStringLimit).
  void heap_of(const H5::H5File& f) {
    const H5::FileCreatPropList pl = f.getCreatePlist();
    std::size_t sizeof_addr = 0, sizeof_size = 0;
    pl.getSizes(sizeof_addr, sizeof_size);
    heap_ = HeapFile{file_, pl.getUserblock(), static_cast<unsigned>(sizeof_size)};
  }
  void require_checksums(bool on) { checksums_ = on; }

  std::string string_attr(const H5::H5Object& obj, const char* name) {
    if (!obj.attrExists(name)) fail(std::string("attribute '") + name + "' is missing");
    H5::Attribute a = obj.openAttribute(name);
    if (a.getTypeClass() != H5T_STRING) fail(std::string("attribute '") + name + "' is not a string");
    if (a.getSpace().getSimpleExtentNpoints() != 1)
      fail(std::string("attribute '") + name + "' is not scalar");
    const H5::StrType type = a.getStrType();
    if (!type.isVariableStr() && type.getSize() > max_string_bytes)
      fail(std::string("attribute '") + name + "' declares " + std::to_string(type.getSize()) +
           " bytes, at most " + std::to_string(max_string_bytes) + " are allowed");
    std::string v;
    bounded(max_string_bytes, std::string("attribute '") + name + "': string", [&] { a.read(type, v); });
    // Fixed-length strings keep their padding; drop trailing NULs.
    while (!v.empty() && v.back() == '\0') v.pop_back();
    return v;
  }

  void check_units(const H5::DataSet& ds, const char* expected) {
    if (!ds.attrExists(units_attr))
      fail(std::string("attribute 'units' is missing (expected '") + expected + "')");
    const std::string u = string_attr(ds, units_attr);
    if (u != expected) fail("units are '" + u + "', expected '" + expected + "'");
  }

  H5::DataSet open(const H5::Group& g, const std::string& group_path, const std::string& name) {
    at(group_path + "/" + name);
    if (!g.nameExists(name)) fail("dataset is missing");
    H5::DataSet ds = g.openDataSet(name);
    if (checksums_ && !has_fletcher32(ds))
      fail("no checksum (schema " + std::to_string(schema_version) +
           " stores every dataset with the Fletcher-32 filter); the file was altered or not written by "
           "chanfrac");
    return ds;
  }

  std::vector<hsize_t> dims(const H5::DataSet& ds) {
    const H5::DataSpace sp = ds.getSpace();
    const int r = sp.getSimpleExtentNdims();
    if (r < 0 || r > rank6) fail("rank " + std::to_string(r) + " is not supported");
    std::vector<hsize_t> d(static_cast<std::size_t>(r));
    if (r > 0) sp.getSimpleExtentDims(d.data());
    return d;
  }

  /// The length of a 1-D dataset, refused above max_axis_entries before anything is read.
  std::size_t length_1d(const H5::DataSet& ds) {
    const auto d = dims(ds);
    if (d.size() != 1) fail("expected a 1-D dataset, found rank " + std::to_string(d.size()));
    if (d[0] > max_axis_entries)
      fail("declares " + std::to_string(d[0]) + " entries, at most " + std::to_string(max_axis_entries) +
           " are allowed");
    return static_cast<std::size_t>(d[0]);
  }

  std::vector<double> axis(const H5::Group& g, const AxisSpec& spec,
                           const std::string& group_path = "/axes") {
    H5::DataSet ds = open(g, group_path, spec.name);
    const std::size_t n = length_1d(ds);
    if (n == 0) fail("axis is empty");
    const H5T_class_t cls = ds.getTypeClass();
    if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail("expected numbers");
    check_units(ds, spec.units);
    std::vector<double> v(n);
    ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
    return v;
  }

  std::vector<std::string> labels(const H5::Group& g) {
    H5::DataSet ds = open(g, "/axes", ax_label.name);
    const std::size_t n = length_1d(ds);
    if (ds.getTypeClass() != H5T_STRING) fail("expected strings");
    check_units(ds, ax_label.units);
    std::vector<std::string> out(n);
    const H5::StrType ftype = ds.getStrType();
    if (ftype.isVariableStr()) {
      std::vector<char*> ptrs(n, nullptr);
      const H5::StrType mtype = vlen_string();
      bounded(max_label_bytes, "variable-length label", [&] { ds.read(ptrs.data(), mtype); });
      for (std::size_t i = 0; i < n; ++i)
        out[i] = ptrs[i] ? std::string(ptrs[i], strnlen(ptrs[i], max_label_bytes)) : "";
      H5::DataSet::vlenReclaim(ptrs.data(), mtype, ds.getSpace());
    } else {
      const std::size_t len = ftype.getSize();
      if (len > max_label_bytes)
        fail("labels of " + std::to_string(len) + " bytes; at most " + std::to_string(max_label_bytes));
      std::vector<char> buf(n * len + 1, '\0');
      H5::StrType mtype(H5::PredType::C_S1, len);
      mtype.setStrpad(ftype.getStrpad());
      ds.read(buf.data(), mtype);
      for (std::size_t i = 0; i < n; ++i) {
        const char* s = &buf[i * len];
        out[i] = std::string(s, strnlen(s, len));
      }
    }
    return out;
  }

  /// A dataset of `shape` (the grid, or the grid and a seed axis) under `group_path`.
  template <class T>
  std::vector<T> field(const H5::Group& g, const std::string& group_path, const std::string& name,
                       const H5::PredType& mem_type, const std::vector<hsize_t>& want, const char* units) {
    H5::DataSet ds = open(g, group_path, name);
    const auto d = dims(ds);
    if (d != want) fail("shape " + shape_text(d) + " does not match the axes " + shape_text(want));
    const H5T_class_t cls = ds.getTypeClass();
    if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail("expected numbers");
    check_units(ds, units);
    std::size_t n = 1;
    for (hsize_t s : want) n *= static_cast<std::size_t>(s);  // bounded (read_axes, read_per_seed)
    std::vector<T> v(n);
    ds.read(v.data(), mem_type);
    return v;
  }

  static std::string shape_text(const std::vector<hsize_t>& d) {
    std::string s = "[";
    for (std::size_t i = 0; i < d.size(); ++i) s += (i ? ", " : "") + std::to_string(d[i]);
    return s + "]";
  }

 private:
  fs::path file_;
  std::optional<HeapFile> heap_;
  std::string where_;
  bool checksums_ = false;
};

/// `pillar_height_mm = X` on a line of the plan text (the [resolution] key), in m; NaN if none.
double plan_pillar_height(const std::string& plan) {
  std::size_t at = 0;
  while (at < plan.size()) {
    const std::size_t end = std::min(plan.find('\n', at), plan.size());
    const std::string line = plan.substr(at, end - at);
    at = end + 1;
    const std::size_t k = line.find_first_not_of(" \t");
    if (k == std::string::npos || line.compare(k, 16, "pillar_height_mm") != 0) continue;
    const std::size_t eq = line.find_first_not_of(" \t", k + 16);
    if (eq == std::string::npos || line[eq] != '=') continue;
    try {
      return std::stod(line.substr(eq + 1)) * 1e-3;
    } catch (const std::exception&) {
      return std::nan("");
    }
  }
  return std::nan("");
}

/// Reads grain_size and initial_pillar_height_m, applying the rules for tables without them (header).
void read_dem_provenance(Reader& r, const H5::Group& root, Provenance& p) {
  r.at("root");
  p.grain_size = root.attrExists("grain_size") ? r.string_attr(root, "grain_size") : "paper-radius";
  if (root.attrExists("initial_pillar_height_m")) {
    r.at("attribute /initial_pillar_height_m");
    H5::Attribute a = root.openAttribute("initial_pillar_height_m");
    if (a.getTypeClass() != H5T_FLOAT || a.getSpace().getSimpleExtentNpoints() != 1)
      r.fail("not a scalar float");
    a.read(H5::PredType::NATIVE_DOUBLE, &p.initial_pillar_height_m);
    if (!(p.initial_pillar_height_m > 0.0 && std::isfinite(p.initial_pillar_height_m)))
      r.fail("value " + std::to_string(p.initial_pillar_height_m) +
             " is outside the allowed range (0, inf) m");
    p.initial_pillar_height_source = "table attribute initial_pillar_height_m";
    return;
  }
  const double from_plan = plan_pillar_height(p.plan_text);
  if (from_plan > 0.0) {
    p.initial_pillar_height_m = from_plan;
    p.initial_pillar_height_source = "not recorded; resolution.pillar_height_mm of the plan text";
  } else {
    p.initial_pillar_height_m = unrecorded_pillar_height_m;
    p.initial_pillar_height_source =
        "not recorded; 6 mm, the channel cell's pillar height when the table was made (its plan sets no "
        "pillar_height_mm)";
  }
}

/// The schema version attribute; sets whether checksums are required.
int read_schema(Reader& r, const H5::Group& root) {
  r.at("attribute /schema_version");
  if (!root.attrExists("schema_version")) r.fail("missing (not a chanfrac response table?)");
  H5::Attribute a = root.openAttribute("schema_version");
  if (a.getTypeClass() != H5T_INTEGER || a.getSpace().getSimpleExtentNpoints() != 1)
    r.fail("not a scalar integer");
  int version = 0;
  a.read(H5::PredType::NATIVE_INT, &version);
  if (version < oldest_schema_version || version > schema_version) {
    r.fail("schema version " + std::to_string(version) + " is not supported (this chanfrac reads versions " +
           std::to_string(oldest_schema_version) + " to " + std::to_string(schema_version) + ")");
  }
  r.require_checksums(version >= 2);
  return version;
}

Provenance read_provenance(Reader& r, const H5::Group& root) {
  std::array<std::string, std::size(root_string_attrs)> prov;
  for (std::size_t i = 0; i < prov.size(); ++i) {
    r.at(std::string("root"));
    prov[i] = r.string_attr(root, root_string_attrs[i]);
  }
  return Provenance{.generator_version = prov[0],
                    .git_commit = prov[1],
                    .created_utc = prov[2],
                    .plan_text = prov[3],
                    .rock_model = prov[4],
                    .geometry = prov[5]};
}

Axes read_axes(Reader& r, const H5::H5File& f) {
  r.at("/axes");
  if (!f.nameExists("/axes")) r.fail("group is missing");
  const H5::Group axes = f.openGroup("/axes");
  const std::vector<std::string> labels = r.labels(axes);
  const std::vector<double> d_min = r.axis(axes, ax_d_min);
  const std::vector<double> d_max = r.axis(axes, ax_d_max);
  const std::vector<double> d_ave = r.axis(axes, ax_d_ave);
  for (const auto* v : {&d_min, &d_max, &d_ave}) {
    if (v->size() != labels.size()) {
      r.fail(std::to_string(v->size()) + " entries but /axes/mesh_label has " +
             std::to_string(labels.size()));
    }
  }
  Axes a;
  for (std::size_t i = 0; i < labels.size(); ++i) a.mesh.push_back({labels[i], d_min[i], d_max[i], d_ave[i]});
  a.concentration_kg_m2 = r.axis(axes, ax_conc);
  a.modulus_Pa = r.axis(axes, ax_modulus);
  a.tau = r.axis(axes, ax_tau);
  a.stress_Pa = r.axis(axes, ax_stress);
  // The grid's node count, before any field is allocated (each axis is already <= max_axis_entries).
  r.at("/axes");
  std::size_t nodes = 1;
  for (std::size_t n : a.shape()) {
    if (n != 0 && nodes > max_table_nodes / n)
      r.fail("the axes make more than " + std::to_string(max_table_nodes) + " nodes");
    nodes *= n;
  }
  return a;
}

std::vector<hsize_t> grid_dims(const Axes& a) {
  const auto s = a.shape();
  return {s[0], s[1], s[2], s[3], s[4]};
}

/// The seed axis length of /seeds/seed, refused above max_axis_entries and when grid × seeds exceeds the
/// node limit (before anything is allocated).
std::size_t seed_axis(Reader& r, const H5::DataSet& ds, std::size_t nodes) {
  const std::size_t n = r.length_1d(ds);
  if (n == 0) r.fail("seed axis is empty");
  if (nodes > max_table_nodes / n)
    r.fail("the grid times the seeds make more than " + std::to_string(max_table_nodes) + " values");
  return n;
}

/// /seeds (optional in schema 3): the seed list, each field per seed and the states.
void read_per_seed(Reader& r, const H5::H5File& f, Table& t) {
  if (!f.nameExists("/seeds")) return;
  const H5::Group g = f.openGroup("/seeds");
  H5::DataSet ds = r.open(g, "/seeds", "seed");
  const std::size_t ns = seed_axis(r, ds, t.axes.size());
  r.check_units(ds, "1");
  t.per_seed.seeds.resize(ns);
  ds.read(t.per_seed.seeds.data(), H5::PredType::NATIVE_UINT64);
  auto shape = grid_dims(t.axes);
  shape.push_back(ns);
  for (std::size_t i = 0; i < field_count; ++i) {
    const auto fld = static_cast<Field>(i);
    t.per_seed.values[i] =
        r.field<double>(g, "/seeds", field_name(fld), H5::PredType::NATIVE_DOUBLE, shape, field_units(fld));
  }
  t.per_seed.state = r.field<unsigned char>(g, "/seeds", "state", H5::PredType::NATIVE_UINT8, shape, "1");
}

/// /conventional and /conventional_seeds (optional in schema 3).
void read_conventional(Reader& r, const H5::H5File& f, Table& t) {
  if (!f.nameExists("/conventional")) return;
  const H5::Group g = f.openGroup("/conventional");
  ConventionalGrid c;
  c.axes = t.axes;
  c.axes.tau = r.axis(g, ax_conventional_tau, "/conventional");
  const std::string gp = "/conventional";
  const auto shape = grid_dims(c.axes);
  if (c.axes.size() > max_table_nodes)
    r.fail("the conventional grid has more than " + std::to_string(max_table_nodes) + " nodes");
  const auto f64 = [&](const H5::Group& grp, const std::string& path, const char* name,
                       const std::vector<hsize_t>& sh, const char* units) {
    return r.field<double>(grp, path, name, H5::PredType::NATIVE_DOUBLE, sh, units);
  };
  c.porosity = f64(g, gp, "porosity", shape, "1");
  c.porosity_spread = f64(g, gp, "porosity_spread", shape, "1");
  c.thickness = f64(g, gp, "thickness", shape, "m");
  c.thickness_spread = f64(g, gp, "thickness_spread", shape, "m");
  c.valid = r.field<unsigned char>(g, gp, "valid", H5::PredType::NATIVE_UINT8, shape, "1");
  c.closed = r.field<unsigned char>(g, gp, "closed", H5::PredType::NATIVE_UINT8, shape, "1");
  c.seeds = r.field<int>(g, gp, "seeds", H5::PredType::NATIVE_INT, shape, "1");
  const std::size_t ns = t.per_seed.count();
  if (ns > 0) {
    r.at("/conventional_seeds");
    if (!f.nameExists("/conventional_seeds")) r.fail("group is missing (the table has /seeds)");
    if (c.axes.size() > max_table_nodes / ns) r.fail("the conventional grid times the seeds is too large");
    const H5::Group gs = f.openGroup("/conventional_seeds");
    auto sd = shape;
    sd.push_back(ns);
    c.seed_porosity = f64(gs, "/conventional_seeds", "porosity", sd, "1");
    c.seed_thickness = f64(gs, "/conventional_seeds", "thickness", sd, "m");
    c.seed_state =
        r.field<unsigned char>(gs, "/conventional_seeds", "state", H5::PredType::NATIVE_UINT8, sd, "1");
  }
  t.conventional = std::move(c);
}

Table read_contents(Reader& r, const H5::H5File& f) {
  Table t;
  const H5::Group root = f.openGroup("/");
  const int version = read_schema(r, root);
  t.provenance = read_provenance(r, root);
  read_dem_provenance(r, root, t.provenance);
  t.provenance.schema_version = version;
  t.provenance.checksummed = version >= 2;
  t.axes = read_axes(r, f);

  r.at("/fields");
  if (!f.nameExists("/fields")) r.fail("group is missing");
  const H5::Group fields = f.openGroup("/fields");
  const auto shape = grid_dims(t.axes);
  const std::string fp = "/fields";
  for (std::size_t i = 0; i < field_count; ++i) {
    const auto fld = static_cast<Field>(i);
    const std::string name = field_name(fld);
    t.values[i] = r.field<double>(fields, fp, name, H5::PredType::NATIVE_DOUBLE, shape, field_units(fld));
    t.spread[i] =
        r.field<double>(fields, fp, name + "_spread", H5::PredType::NATIVE_DOUBLE, shape, field_units(fld));
  }
  t.valid = r.field<unsigned char>(fields, fp, "valid", H5::PredType::NATIVE_UINT8, shape, "1");
  t.seeds = r.field<int>(fields, fp, "seeds", H5::PredType::NATIVE_INT, shape, "1");
  t.closed.assign(t.axes.size(), 0);
  if (version >= 3) {
    t.closed = r.field<unsigned char>(fields, fp, "closed", H5::PredType::NATIVE_UINT8, shape, "1");
    read_per_seed(r, f, t);
    read_conventional(r, f, t);
  }
  r.at("");
  return t;
}

/// "/fields/<name>: " or "/axes/<name>: " for a validate() message about a field or an axis, so the
/// refusal names the dataset.
std::string dataset_of(const std::string& message) {
  for (const auto& [tag, group] :
       {std::pair{"table field ", "/fields/"}, std::pair{"table axis ", "/axes/"}}) {
    const std::string t = tag;
    if (message.rfind(t, 0) != 0) continue;
    const std::size_t end = message.find_first_of(" =[", t.size());
    return group + message.substr(t.size(), end - t.size()) + ": ";
  }
  return {};
}

}  // namespace

Table read_table(const fs::path& file) {
  H5::Exception::dontPrint();
  Reader r(file);
  std::error_code ec;
  if (!fs::exists(file, ec)) r.fail("no such file");
  if (!fs::is_regular_file(file, ec)) r.fail("not a regular file");
  {
    std::ifstream probe(file, std::ios::binary);
    if (!probe) r.fail("cannot open for reading");
  }
  Table t;
  try {
    if (!H5::H5File::isHdf5(file.string())) r.fail("not an HDF5 file");
    const H5::H5File f(file.string(), H5F_ACC_RDONLY);
    r.heap_of(f);
    t = read_contents(r, f);
  } catch (const H5::Exception& e) {
    const std::string why = hdf5_detail(e);
    const bool checksum =
        why.find("Fletcher32") != std::string::npos || why.find("checksum") != std::string::npos;
    r.fail(std::string(checksum ? "checksum mismatch: the file is corrupt" : "corrupt or unreadable HDF5") +
           " (" + why + ")");
  }
  try {
    validate_response(t);
  } catch (const std::invalid_argument& e) {
    throw TableError(file.string() + ": " + dataset_of(e.what()) + e.what());
  }
  return t;
}

double pillar_height_from_plan_text_m(const std::string& plan_text) { return plan_pillar_height(plan_text); }

}  // namespace chanfrac::surrogate
