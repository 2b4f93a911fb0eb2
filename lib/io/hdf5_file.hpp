// ridgedem/io/hdf5_file.hpp — a thin RAII layer over the HDF5 C API (io/ only): files, groups, attributes and
// contiguous datasets of numbers and strings. Every failure throws ridgedem::Error naming the file and object;
// the HDF5 library's own error printing is switched off. Files are created with the HDF5 1.8 format as the
// lower bound (dense attribute storage, so long attributes such as the resolved case text are allowed).
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ridgedem::io::h5 {

/// An owned HDF5 identifier, closed with the matching H5?close.
class Id {
 public:
  Id() = default;
  explicit Id(hid_t id) : id_(id) {}
  Id(Id&& o) noexcept : id_(o.id_) { o.id_ = -1; }
  Id& operator=(Id&& o) noexcept {
    if (this != &o) { reset(); id_ = o.id_; o.id_ = -1; }
    return *this;
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() { reset(); }
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset();

 private:
  hid_t id_ = -1;
};

/// File format lower bound: HDF5 1.8 (results: readable by older tools) or 1.10 (checkpoints: a dataset stored
/// as one chunk then needs no B-tree index, which matters for files of many small packed datasets).
enum class Format { v18, v110 };
/// Creates (truncates) a file. Throws Error on failure.
Id create_file(const std::string& path, Format format = Format::v18);
/// Opens an existing file read-only or read-write.
Id open_file(const std::string& path, bool writable = false);
/// Creates a group (parents must exist) / opens one.
Id create_group(hid_t loc, const std::string& name);
Id open_group(hid_t loc, const std::string& name);
/// True if the link `path` exists below loc (every intermediate link must exist too).
bool exists(hid_t loc, const std::string& path);
/// Removes a link (group or dataset).
void remove(hid_t loc, const std::string& path);
/// Names of the links in a group (in the library's name order).
std::vector<std::string> list(hid_t loc, const std::string& group);

void write_attr(hid_t obj, const std::string& name, const std::string& value);
void write_attr(hid_t obj, const std::string& name, double value);
void write_attr(hid_t obj, const std::string& name, std::int64_t value);
void write_attr(hid_t obj, const std::string& name, std::uint64_t value);
inline void write_attr(hid_t obj, const std::string& name, const char* value) { write_attr(obj, name, std::string(value)); }
inline void write_attr(hid_t obj, const std::string& name, int value) { write_attr(obj, name, std::int64_t{value}); }
bool has_attr(hid_t obj, const std::string& name);
std::string read_attr_string(hid_t obj, const std::string& name);
double read_attr_double(hid_t obj, const std::string& name);
std::int64_t read_attr_int(hid_t obj, const std::string& name);
std::uint64_t read_attr_uint(hid_t obj, const std::string& name);

/// How a dataset is stored: contiguous (results, read by any tool), or packed: one chunk with the shuffle and
/// deflate filters and a Fletcher-32 checksum (checkpoints: compact, and a damaged dataset fails to read).
enum class Storage { contiguous, packed };

/// Writes a dataset of shape `dims` (row-major). T: double, int32, int64, uint8, uint64.
template <class T>
void write_dataset(hid_t loc, const std::string& name, const T* data, const std::vector<hsize_t>& dims,
                   Storage storage = Storage::contiguous);
template <class T>
void write_dataset(hid_t loc, const std::string& name, const std::vector<T>& data,
                   Storage storage = Storage::contiguous) {
  write_dataset(loc, name, data.data(), {static_cast<hsize_t>(data.size())}, storage);
}
/// Reads a whole dataset (converted to T); `dims` receives its shape if non-null. A packed dataset whose
/// checksum fails throws Error saying the file is damaged.
template <class T>
std::vector<T> read_dataset(hid_t loc, const std::string& name, std::vector<hsize_t>* dims = nullptr);

/// A scalar string dataset (for long text).
void write_string_dataset(hid_t loc, const std::string& name, const std::string& value);
std::string read_string_dataset(hid_t loc, const std::string& name);

/// "HDF5 1.10.8".
std::string library_version();

}  // namespace ridgedem::io::h5
