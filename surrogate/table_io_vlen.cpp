// VlenStringLimit (table_io_vlen.hpp): a soft HDF5 conversion function for vlen→vlen paths that checks
// the stored lengths of disk strings against the thread's limit and then calls HDF5's own function.
#include "surrogate/table_io_vlen.hpp"

#include <H5Cpp.h>

#include <mutex>
#include <stdexcept>

namespace chanfrac::surrogate::detail {

namespace {

thread_local VlenStringLimit* active = nullptr;
H5T_conv_t hdf5_vlen_conv = nullptr;  // HDF5's vlen→vlen conversion (H5T__conv_vlen), found once

/// A disk-located vlen string has a 4-byte length, a file address and a 4-byte heap index (at least
/// 10 bytes); in memory it is a char* — the size tells the two apart.
bool is_disk_string(hid_t type) { return H5Tis_variable_str(type) > 0 && H5Tget_size(type) != sizeof(char*); }

std::uint64_t stored_length(const unsigned char* element) {
  return std::uint64_t{element[0]} | std::uint64_t{element[1]} << 8 | std::uint64_t{element[2]} << 16 |
         std::uint64_t{element[3]} << 24;
}

/// True if every disk string in the conversion buffer is within the active limit.
bool within_limit(hid_t src, std::size_t nelmts, std::size_t buf_stride, const void* buf) {
  if (active == nullptr || buf == nullptr || !is_disk_string(src)) return true;
  const std::size_t stride = buf_stride != 0 ? buf_stride : H5Tget_size(src);
  const auto* bytes = static_cast<const unsigned char*>(buf);
  for (std::size_t i = 0; i < nelmts; ++i) {
    const std::uint64_t len = stored_length(bytes + i * stride);
    if (len > active->max_bytes()) {
      active->refuse(len, i);
      return false;
    }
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

VlenStringLimit::VlenStringLimit(std::size_t max_bytes) : max_bytes_(max_bytes), outer_(active) {
  static std::once_flag once;
  std::call_once(once, install);
  active = this;
}

VlenStringLimit::~VlenStringLimit() { active = outer_; }

void VlenStringLimit::refuse(std::uint64_t length, std::size_t element) {
  if (claimed_ != 0) return;
  claimed_ = length;
  element_ = element;
}

}  // namespace chanfrac::surrogate::detail
