// VlenStringLimit (table_io_vlen.hpp): a soft HDF5 conversion function for vlen→vlen paths that checks
// the stored lengths of disk strings against the thread's limit and then calls HDF5's own function.
#include "surrogate/table_io_vlen.hpp"

#include <H5Cpp.h>

#include <fstream>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace chanfrac::surrogate::detail {

namespace {

thread_local VlenStringLimit* active = nullptr;
H5T_conv_t hdf5_vlen_conv = nullptr;  // HDF5's vlen→vlen conversion (H5T__conv_vlen), found once

/// A disk-located vlen string has a 4-byte length, a file address and a 4-byte heap index (at least
/// 10 bytes); in memory it is a char* — the size tells the two apart.
bool is_disk_string(hid_t type) { return H5Tis_variable_str(type) > 0 && H5Tget_size(type) != sizeof(char*); }

/// A little-endian unsigned integer of `n` bytes (the file format's byte order).
std::uint64_t le(const unsigned char* p, std::size_t n) {
  std::uint64_t v = 0;
  for (std::size_t i = n; i-- > 0;) v = v << 8 | p[i];
  return v;
}

std::uint64_t stored_length(const unsigned char* element) { return le(element, 4); }

/// Why the heap object (collection at `addr`, index `idx`) of a string of `len` bytes cannot be read
/// safely, or "" if it can. Walks the collection as HDF5 does (H5HG__cache_heap_deserialize: objects of
/// index, reference count, reserved, size, then the data padded to 8 bytes; a later object of the same
/// index replaces an earlier one).
std::string heap_problem(const HeapFile& h, std::uint64_t addr, std::uint64_t idx, std::uint64_t len) {
  const std::string where = "its global heap object (collection at " + std::to_string(addr) + ", index " +
                            std::to_string(idx) + ")";
  std::ifstream in(h.path, std::ios::binary);
  std::error_code ec;
  const std::uint64_t file_size = std::filesystem::file_size(h.path, ec);
  const std::size_t hdr = 8 + h.sizeof_size, obj_hdr = 8 + h.sizeof_size;
  std::vector<unsigned char> head(hdr);
  const std::uint64_t at = h.base + addr;
  if (ec || !in || idx == 0 || at > file_size || file_size - at < hdr) return where + " is outside the file";
  in.seekg(static_cast<std::streamoff>(at));
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(hdr));
  const std::uint64_t size = le(head.data() + 8, h.sizeof_size);
  if (!in || std::string(head.begin(), head.begin() + 4) != "GCOL" || size < hdr || size > file_size - at)
    return where + " is not a valid collection";
  std::vector<unsigned char> c(static_cast<std::size_t>(size));
  in.seekg(static_cast<std::streamoff>(at));
  in.read(reinterpret_cast<char*>(c.data()), static_cast<std::streamsize>(size));
  if (!in) return where + " cannot be read";
  bool found = false;
  std::uint64_t obj_size = 0, obj_end = 0;
  for (std::uint64_t p = hdr; p + obj_hdr <= size;) {
    const std::uint64_t i = le(&c[p], 2), n = le(&c[p + 8], h.sizeof_size);
    if (i == idx) {
      found = true;
      obj_size = n;
      obj_end = n > size ? size + 1 : p + obj_hdr + n;  // past the end when it does not fit
    }
    const std::uint64_t need = i > 0 ? obj_hdr + ((n + 7) & ~std::uint64_t{7}) : n;
    if (need == 0) return where + ": its collection has an empty free-space object (it cannot be walked)";
    if (n > size || need > size - p) break;
    p += need;
  }
  if (!found) return where + " does not exist";
  if (obj_end > size) return where + " records " + std::to_string(obj_size) + " bytes, beyond its collection";
  if (obj_size > len)
    return where + " records " + std::to_string(obj_size) + " bytes for a string of " + std::to_string(len);
  return "";
}

/// The disk element's heap id: the address (sizeof_addr = element size − 8 bytes) and the index.
bool heap_ok(const unsigned char* e, std::size_t elem_size, std::uint64_t len, std::size_t i) {
  if (active->heap() == nullptr || elem_size < 10) return true;
  const std::size_t sizeof_addr = elem_size - 8;
  const std::uint64_t addr = le(e + 4, sizeof_addr), idx = le(e + 4 + sizeof_addr, 4);
  if (addr == 0 && len == 0) return true;  // an empty (nil) string has no heap object
  std::string why = heap_problem(*active->heap(), addr, idx, len);
  if (why.empty()) return true;
  active->refuse_heap(std::move(why), i);
  return false;
}

/// True if every disk string in the conversion buffer is within the active limit.
bool within_limit(hid_t src, std::size_t nelmts, std::size_t buf_stride, const void* buf) {
  if (active == nullptr || buf == nullptr || !is_disk_string(src)) return true;
  const std::size_t elem_size = H5Tget_size(src);
  const std::size_t stride = buf_stride != 0 ? buf_stride : elem_size;
  const auto* bytes = static_cast<const unsigned char*>(buf);
  for (std::size_t i = 0; i < nelmts; ++i) {
    const std::uint64_t len = stored_length(bytes + i * stride);
    if (len > active->max_bytes()) {
      active->refuse(len, i);
      return false;
    }
    if (!heap_ok(bytes + i * stride, elem_size, len, i)) return false;
  }
  return true;
}

herr_t guarded_vlen_conv(hid_t src, hid_t dst, H5T_cdata_t* cdata, std::size_t nelmts, std::size_t buf_stride,
                         std::size_t bkg_stride, void* buf, void* bkg, hid_t dxpl) {
  if (cdata->command == H5T_CONV_CONV && !within_limit(src, nelmts, buf_stride, buf)) return -1;
  return hdf5_vlen_conv(src, dst, cdata, nelmts, buf_stride, bkg_stride, buf, bkg, dxpl);
}

/// Finds HDF5's vlen→vlen function (on a path between two vlen sequence types: strings and sequences
/// are one datatype class inside HDF5, converted by the same function) and registers the guard in
/// front of it for that class.
void install() {
  const hid_t a = H5Tvlen_create(H5T_NATIVE_INT);
  const hid_t b = H5Tvlen_create(H5T_NATIVE_LONG);
  H5T_cdata_t* cdata = nullptr;
  const bool ok = a >= 0 && b >= 0 && (hdf5_vlen_conv = H5Tfind(a, b, &cdata)) != nullptr &&
                  H5Tregister(H5T_PERS_SOFT, "chanfrac vlen length guard", a, b, guarded_vlen_conv) >= 0;
  if (a >= 0) H5Tclose(a);
  if (b >= 0) H5Tclose(b);
  if (!ok) throw std::runtime_error("HDF5: cannot install the variable-length string guard");
}

}  // namespace

VlenStringLimit::VlenStringLimit(std::size_t max_bytes, const HeapFile* heap)
    : max_bytes_(max_bytes), heap_(heap), outer_(active) {
  static std::once_flag once;
  std::call_once(once, install);
  active = this;
}

VlenStringLimit::~VlenStringLimit() { active = outer_; }

void VlenStringLimit::refuse_heap(std::string problem, std::size_t element) {
  if (claimed_ != 0 || !problem_.empty()) return;
  problem_ = std::move(problem);
  element_ = element;
}

void VlenStringLimit::refuse(std::uint64_t length, std::size_t element) {
  if (claimed_ != 0 || !problem_.empty()) return;
  claimed_ = length;
  element_ = element;
}

}  // namespace chanfrac::surrogate::detail
