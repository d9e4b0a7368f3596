// HDF5 reader/writer of the response table. The only translation unit that includes HDF5 (C++ API).
// Every HDF5 exception is caught here and turned into a TableError that names the file and the
// dataset or attribute being handled; HDF5's own error printing is switched off.
#include "surrogate/table_io.hpp"

#include <H5Cpp.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <exception>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace chanfrac::surrogate {

namespace {

namespace fs = std::filesystem;

constexpr int rank5 = 5;
constexpr const char* units_attr = "units";

/// One 1-D axis dataset: its name under /axes and its units.
struct AxisSpec {
  const char* name;
  const char* units;
};
constexpr AxisSpec ax_label{"mesh_label", "label"};
constexpr AxisSpec ax_d_min{"mesh_d_min", "m"};
constexpr AxisSpec ax_d_max{"mesh_d_max", "m"};
constexpr AxisSpec ax_d_ave{"mesh_d_ave", "m"};
constexpr AxisSpec ax_conc{"concentration", "kg/m^2"};
constexpr AxisSpec ax_modulus{"modulus", "Pa"};
constexpr AxisSpec ax_tau{"tau", "1"};
constexpr AxisSpec ax_stress{"stress", "Pa"};

constexpr const char* root_string_attrs[] = {"generator_version", "git_commit", "created_utc", "plan",
                                             "rock_model",        "geometry"};

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

H5::StrType vlen_string() { return H5::StrType(H5::PredType::C_S1, H5T_VARIABLE); }

// ---------------------------------------------------------------- writing

void write_string_attr(H5::H5Object& obj, const char* name, const std::string& value) {
  const H5::StrType type = vlen_string();
  H5::Attribute a = obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  a.write(type, value);
}

void write_units(H5::DataSet& ds, const char* units) { write_string_attr(ds, units_attr, units); }

void write_axis(H5::Group& g, const AxisSpec& spec, const std::vector<double>& v) {
  const hsize_t n = v.size();
  H5::DataSet ds = g.createDataSet(spec.name, H5::PredType::IEEE_F64LE, H5::DataSpace(1, &n));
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
  H5::DataSet ds = g.createDataSet(ax_label.name, type, H5::DataSpace(1, &n));
  ds.write(buf.data(), type);
  write_units(ds, ax_label.units);
}

/// Chunk: the trailing axes whole, leading axes cut to 1 until a chunk holds at most 32768 values.
std::array<hsize_t, rank5> chunk_dims(const std::array<hsize_t, rank5>& dims) {
  std::array<hsize_t, rank5> c = dims;
  for (int i = 0; i < rank5 - 1; ++i) {
    hsize_t prod = 1;
    for (hsize_t d : c) prod *= d;
    if (prod <= 32768) break;
    c[static_cast<std::size_t>(i)] = 1;
  }
  return c;
}

void write_field(H5::Group& g, const std::string& name, const H5::PredType& file_type,
                 const H5::PredType& mem_type, const void* data, const std::array<hsize_t, rank5>& dims,
                 const char* units) {
  H5::DSetCreatPropList plist;
  const auto chunk = chunk_dims(dims);
  plist.setChunk(rank5, chunk.data());
  plist.setShuffle();
  plist.setDeflate(6);
  H5::DataSet ds = g.createDataSet(name, file_type, H5::DataSpace(rank5, dims.data()), plist);
  ds.write(data, mem_type);
  write_units(ds, units);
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
  write_string_attr(root, "created_utc", p.created_utc.empty() ? now_utc() : p.created_utc);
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

  const auto s = a.shape();
  const std::array<hsize_t, rank5> dims{s[0], s[1], s[2], s[3], s[4]};
  H5::Group fields = f.createGroup("/fields");
  for (std::size_t i = 0; i < field_count; ++i) {
    const auto fld = static_cast<Field>(i);
    const std::string name = field_name(fld);
    write_field(fields, name, H5::PredType::IEEE_F64LE, H5::PredType::NATIVE_DOUBLE, t.values[i].data(), dims,
                field_units(fld));
    write_field(fields, name + "_spread", H5::PredType::IEEE_F64LE, H5::PredType::NATIVE_DOUBLE,
                t.spread[i].data(), dims, field_units(fld));
  }
  write_field(fields, "valid", H5::PredType::STD_U8LE, H5::PredType::NATIVE_UINT8, t.valid.data(), dims, "1");
  write_field(fields, "seeds", H5::PredType::STD_I32LE, H5::PredType::NATIVE_INT, t.seeds.data(), dims, "1");
}

// ---------------------------------------------------------------- reading

/// Reader state: the file name for messages and the object currently being read.
class Reader {
 public:
  explicit Reader(fs::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw TableError(file_.string() + ": " + where_ + (where_.empty() ? "" : ": ") + what);
  }
  void at(std::string where) { where_ = std::move(where); }
  const std::string& where() const { return where_; }
  const fs::path& file() const { return file_; }

  std::string string_attr(const H5::H5Object& obj, const char* name) {
    if (!obj.attrExists(name)) fail(std::string("attribute '") + name + "' is missing");
    H5::Attribute a = obj.openAttribute(name);
    if (a.getTypeClass() != H5T_STRING) fail(std::string("attribute '") + name + "' is not a string");
    if (a.getSpace().getSimpleExtentNpoints() != 1)
      fail(std::string("attribute '") + name + "' is not scalar");
    std::string v;
    a.read(a.getStrType(), v);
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
    return g.openDataSet(name);
  }

  std::vector<hsize_t> dims(const H5::DataSet& ds) {
    const H5::DataSpace sp = ds.getSpace();
    const int r = sp.getSimpleExtentNdims();
    std::vector<hsize_t> d(static_cast<std::size_t>(std::max(r, 0)));
    if (r > 0) sp.getSimpleExtentDims(d.data());
    return d;
  }

  std::vector<double> axis(const H5::Group& g, const AxisSpec& spec) {
    H5::DataSet ds = open(g, "/axes", spec.name);
    const auto d = dims(ds);
    if (d.size() != 1) fail("expected a 1-D dataset, found rank " + std::to_string(d.size()));
    if (d[0] == 0) fail("axis is empty");
    const H5T_class_t cls = ds.getTypeClass();
    if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail("expected numbers");
    check_units(ds, spec.units);
    std::vector<double> v(d[0]);
    ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
    return v;
  }

  std::vector<std::string> labels(const H5::Group& g) {
    H5::DataSet ds = open(g, "/axes", ax_label.name);
    const auto d = dims(ds);
    if (d.size() != 1) fail("expected a 1-D dataset, found rank " + std::to_string(d.size()));
    if (ds.getTypeClass() != H5T_STRING) fail("expected strings");
    check_units(ds, ax_label.units);
    const std::size_t n = d[0];
    std::vector<std::string> out(n);
    const H5::StrType ftype = ds.getStrType();
    if (ftype.isVariableStr()) {
      std::vector<char*> ptrs(n, nullptr);
      const H5::StrType mtype = vlen_string();
      ds.read(ptrs.data(), mtype);
      for (std::size_t i = 0; i < n; ++i) out[i] = ptrs[i] ? ptrs[i] : "";
      H5::DataSet::vlenReclaim(ptrs.data(), mtype, ds.getSpace());
    } else {
      const std::size_t len = ftype.getSize();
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

  template <class T>
  std::vector<T> field(const H5::Group& g, const std::string& name, const H5::PredType& mem_type,
                       const std::array<std::size_t, rank5>& shape, const char* units) {
    H5::DataSet ds = open(g, "/fields", name);
    const auto d = dims(ds);
    const std::vector<hsize_t> want(shape.begin(), shape.end());
    if (d != want) fail("shape " + shape_text(d) + " does not match the axes " + shape_text(want));
    const H5T_class_t cls = ds.getTypeClass();
    if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail("expected numbers");
    check_units(ds, units);
    std::size_t n = 1;
    for (std::size_t s : shape) n *= s;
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
  std::string where_;
};

void check_increasing(Reader& r, const std::string& dataset, const std::vector<double>& v) {
  r.at(dataset);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) r.fail("value at index " + std::to_string(i) + " is not finite");
    if (i > 0 && !(v[i] > v[i - 1])) {
      r.fail("axis is not strictly increasing at index " + std::to_string(i) + " (" +
             std::to_string(v[i - 1]) + " then " + std::to_string(v[i]) + ")");
    }
  }
}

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

Table read_contents(Reader& r, const H5::H5File& f) {
  Table t;
  const H5::Group root = f.openGroup("/");
  r.at("attribute /schema_version");
  if (!root.attrExists("schema_version")) r.fail("missing (not a chanfrac response table?)");
  {
    H5::Attribute a = root.openAttribute("schema_version");
    if (a.getTypeClass() != H5T_INTEGER || a.getSpace().getSimpleExtentNpoints() != 1)
      r.fail("not a scalar integer");
    int version = 0;
    a.read(H5::PredType::NATIVE_INT, &version);
    if (version != schema_version) {
      r.fail("schema version " + std::to_string(version) + " is not supported (this chanfrac reads version " +
             std::to_string(schema_version) + ")");
    }
  }
  std::array<std::string, std::size(root_string_attrs)> prov;
  for (std::size_t i = 0; i < prov.size(); ++i) {
    r.at(std::string("root"));
    prov[i] = r.string_attr(root, root_string_attrs[i]);
  }
  t.provenance = Provenance{.generator_version = prov[0],
                            .git_commit = prov[1],
                            .created_utc = prov[2],
                            .plan_text = prov[3],
                            .rock_model = prov[4],
                            .geometry = prov[5]};
  read_dem_provenance(r, root, t.provenance);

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
  for (std::size_t i = 0; i < labels.size(); ++i)
    t.axes.mesh.push_back({labels[i], d_min[i], d_max[i], d_ave[i]});
  t.axes.concentration_kg_m2 = r.axis(axes, ax_conc);
  t.axes.modulus_Pa = r.axis(axes, ax_modulus);
  t.axes.tau = r.axis(axes, ax_tau);
  t.axes.stress_Pa = r.axis(axes, ax_stress);
  check_increasing(r, "/axes/mesh_d_ave", d_ave);
  check_increasing(r, "/axes/concentration", t.axes.concentration_kg_m2);
  check_increasing(r, "/axes/modulus", t.axes.modulus_Pa);
  check_increasing(r, "/axes/tau", t.axes.tau);
  check_increasing(r, "/axes/stress", t.axes.stress_Pa);

  r.at("/fields");
  if (!f.nameExists("/fields")) r.fail("group is missing");
  const H5::Group fields = f.openGroup("/fields");
  const auto shape = t.axes.shape();
  for (std::size_t i = 0; i < field_count; ++i) {
    const auto fld = static_cast<Field>(i);
    const std::string name = field_name(fld);
    t.values[i] = r.field<double>(fields, name, H5::PredType::NATIVE_DOUBLE, shape, field_units(fld));
    t.spread[i] =
        r.field<double>(fields, name + "_spread", H5::PredType::NATIVE_DOUBLE, shape, field_units(fld));
  }
  t.valid = r.field<unsigned char>(fields, "valid", H5::PredType::NATIVE_UINT8, shape, "1");
  t.seeds = r.field<int>(fields, "seeds", H5::PredType::NATIVE_INT, shape, "1");

  // Values at valid nodes must be finite; name the node in table coordinates.
  const Axes& a = t.axes;
  for (std::size_t i = 0; i < field_count; ++i) {
    for (const bool spread : {false, true}) {
      const std::vector<double>& v = spread ? t.spread[i] : t.values[i];
      for (std::size_t k = 0; k < v.size(); ++k) {
        if (!t.valid[k] || std::isfinite(v[k])) continue;
        std::size_t rest = k;
        const std::size_t is = rest % shape[4];
        rest /= shape[4];
        const std::size_t it = rest % shape[3];
        rest /= shape[3];
        const std::size_t ie = rest % shape[2];
        rest /= shape[2];
        const std::size_t ic = rest % shape[1];
        const std::size_t im = rest / shape[1];
        r.at(std::string("/fields/") + field_name(static_cast<Field>(i)) + (spread ? "_spread" : ""));
        r.fail("non-finite value at valid node [" + std::to_string(im) + ", " + std::to_string(ic) + ", " +
               std::to_string(ie) + ", " + std::to_string(it) + ", " + std::to_string(is) + "] (mesh " +
               a.mesh[im].label + ", c " + std::to_string(a.concentration_kg_m2[ic]) + " kg/m^2, E " +
               std::to_string(a.modulus_Pa[ie] * 1e-9) + " GPa, tau " + std::to_string(a.tau[it]) +
               ", sigma " + std::to_string(a.stress_Pa[is] * 1e-6) + " MPa)");
      }
    }
  }
  r.at("");
  return t;
}

/// H5Ewalk2 callback: keep the most specific (first, walking upward) error description.
herr_t innermost_error(unsigned n, const H5E_error2_t* err, void* out) {
  if (n == 0 && err != nullptr && err->desc != nullptr) *static_cast<std::string*>(out) = err->desc;
  return 0;
}

/// The C++ exception's message plus, when HDF5's error stack still holds it, the root cause
/// (e.g. "truncated file: eof = ..."). Call straight from the catch block.
std::string hdf5_detail(const H5::Exception& e) {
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

}  // namespace

void write_table(const fs::path& file, const Table& table) {
  validate(table);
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
  try {
    {
      H5::H5File f(tmp.string(), H5F_ACC_EXCL);
      write_contents(f, table);
      f.close();
    }
    fs::rename(tmp, file);
  } catch (const H5::Exception& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw TableError(file.string() + ": cannot write table: " + hdf5_detail(e));
  } catch (const fs::filesystem_error& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw TableError(file.string() + ": cannot write table: " + e.what());
  }
}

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
    t = read_contents(r, f);
  } catch (const H5::Exception& e) {
    r.fail("corrupt or unreadable HDF5 (" + hdf5_detail(e) + ")");
  }
  try {
    validate(t);
  } catch (const std::invalid_argument& e) {
    throw TableError(file.string() + ": " + e.what());
  }
  return t;
}

double pillar_height_from_plan_text_m(const std::string& plan_text) { return plan_pillar_height(plan_text); }

}  // namespace chanfrac::surrogate
