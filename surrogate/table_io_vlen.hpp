#pragma once
// Internal to surrogate (table_read.cpp): a bound on variable-length strings that holds *before* HDF5
// allocates them. HDF5 1.10's vlen conversion (H5T__conv_vlen) allocates and zeroes a buffer of each
// string's stored length, then a second one for the result, before it reads the heap object; a 24 KB
// file whose labels claim 2^31 bytes made the reader take 4 GB. Neither H5Dvlen_get_buf_size (it
// converts the same way) nor a vlen memory manager (it is called after the first buffer) can stop
// that. VlenStringLimit installs, once per process, a soft conversion function in front of HDF5's own
// vlen→vlen one: while a limit is in scope on the calling thread, it reads the stored length of every
// disk string from the raw elements handed to the conversion (4-byte little-endian length, then the
// heap id) and fails the conversion if one exceeds the limit; otherwise it calls HDF5's function
// unchanged. It covers datasets of any layout and attributes alike.
// Given the file (HeapFile), it also checks each string's global-heap object before HDF5 reads it:
// HDF5 1.10.8 copies the object's recorded size into the buffer sized by the stored length without
// comparing the two, so a corrupt heap (fuzz finding repro-vlen-heap-object-size.h5) overran the buffer.
// The object must exist in its collection, lie inside it, and be no larger than the stored length.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace chanfrac::surrogate::detail {

/// The file whose global heap holds the strings: path, base address (the user block) and the width of
/// its length fields (H5Pget_sizes).
struct HeapFile {
  std::filesystem::path path;
  std::uint64_t base = 0;
  unsigned sizeof_size = 8;
};

/// While alive, variable-length strings read on this thread are refused above `max_bytes` before HDF5
/// allocates them: the read fails (H5::Exception) and claimed() gives the first length over the limit;
/// with `heap`, a string whose heap object is missing or larger than its stored length is refused too
/// (problem() says which).
class VlenStringLimit {
 public:
  explicit VlenStringLimit(std::size_t max_bytes, const HeapFile* heap = nullptr);
  ~VlenStringLimit();
  VlenStringLimit(const VlenStringLimit&) = delete;
  VlenStringLimit& operator=(const VlenStringLimit&) = delete;

  /// The first stored length above the limit that a read on this thread met (0: none).
  [[nodiscard]] std::uint64_t claimed() const { return claimed_; }
  /// Its element index in the dataset or attribute being read.
  [[nodiscard]] std::size_t element() const { return element_; }
  [[nodiscard]] std::size_t max_bytes() const { return max_bytes_; }
  [[nodiscard]] const HeapFile* heap() const { return heap_; }
  /// The first heap-object problem met (empty: none).
  [[nodiscard]] const std::string& problem() const { return problem_; }

  /// Called by the conversion guard: records the first refusal.
  void refuse(std::uint64_t length, std::size_t element);
  void refuse_heap(std::string problem, std::size_t element);

 private:
  std::size_t max_bytes_;
  const HeapFile* heap_;
  std::string problem_;
  std::uint64_t claimed_ = 0;
  std::size_t element_ = 0;
  VlenStringLimit* outer_;
};

}  // namespace chanfrac::surrogate::detail
