// ridgedem/io/hdf5_file.cpp — RAII helpers over the HDF5 C API (see hdf5_file.hpp).
#include "io/hdf5_file.hpp"

#include <cstring>

#include "core/error.hpp"

namespace ridgedem::io::h5 {
namespace {

struct Quiet {
  Quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
void quiet() { static Quiet q; }

[[noreturn]] void fail(const std::string& what) { throw Error("HDF5: " + what); }

std::string file_of(hid_t obj) {
  char buf[1024];
  ssize_t n = H5Fget_name(obj, buf, sizeof buf);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string("?");
}

template <class T>
hid_t mem_type();
template <> hid_t mem_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> hid_t mem_type<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> hid_t mem_type<std::int64_t>() { return H5T_NATIVE_INT64; }
template <> hid_t mem_type<std::uint8_t>() { return H5T_NATIVE_UINT8; }
template <> hid_t mem_type<std::uint64_t>() { return H5T_NATIVE_UINT64; }
template <class T>
hid_t file_type();
template <> hid_t file_type<double>() { return H5T_IEEE_F64LE; }
template <> hid_t file_type<std::int32_t>() { return H5T_STD_I32LE; }
template <> hid_t file_type<std::int64_t>() { return H5T_STD_I64LE; }
template <> hid_t file_type<std::uint8_t>() { return H5T_STD_U8LE; }
template <> hid_t file_type<std::uint64_t>() { return H5T_STD_U64LE; }

Id string_type(std::size_t len) {
  Id t(H5Tcopy(H5T_C_S1));
  H5Tset_size(t, len == 0 ? 1 : len);
  H5Tset_strpad(t, H5T_STR_NULLPAD);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}

template <class T>
void write_scalar_attr(hid_t obj, const std::string& name, T value) {
  quiet();
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  Id space(H5Screate(H5S_SCALAR));
  Id a(H5Acreate2(obj, name.c_str(), file_type<T>(), space, H5P_DEFAULT, H5P_DEFAULT));
  if (!a.valid() || H5Awrite(a, mem_type<T>(), &value) < 0) fail("cannot write attribute " + name + " in " + file_of(obj));
}

template <class T>
T read_scalar_attr(hid_t obj, const std::string& name) {
  quiet();
  Id a(H5Aopen(obj, name.c_str(), H5P_DEFAULT));
  T v{};
  if (!a.valid() || H5Aread(a, mem_type<T>(), &v) < 0) fail("cannot read attribute " + name + " in " + file_of(obj));
  return v;
}

}  // namespace

void Id::reset() {
  if (id_ < 0) return;
  switch (H5Iget_type(id_)) {
    case H5I_FILE: H5Fclose(id_); break;
    case H5I_GROUP: H5Gclose(id_); break;
    case H5I_DATASET: H5Dclose(id_); break;
    case H5I_DATASPACE: H5Sclose(id_); break;
    case H5I_DATATYPE: H5Tclose(id_); break;
    case H5I_ATTR: H5Aclose(id_); break;
    case H5I_GENPROP_LST: H5Pclose(id_); break;
    default: break;
  }
  id_ = -1;
}

Id create_file(const std::string& path, Format format) {
  quiet();
  Id fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_libver_bounds(fapl, format == Format::v110 ? H5F_LIBVER_V110 : H5F_LIBVER_V18, H5F_LIBVER_LATEST);
  Id f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl));
  if (!f.valid()) fail("cannot create " + path);
  return f;
}

Id open_file(const std::string& path, bool writable) {
  quiet();
  Id f(H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!f.valid()) fail("cannot open " + path + (writable ? " for writing" : "") + " (missing or not an HDF5 file)");
  return f;
}

Id create_group(hid_t loc, const std::string& name) {
  quiet();
  Id g(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (!g.valid()) fail("cannot create group " + name + " in " + file_of(loc));
  return g;
}

Id open_group(hid_t loc, const std::string& name) {
  quiet();
  Id g(H5Gopen2(loc, name.c_str(), H5P_DEFAULT));
  if (!g.valid()) fail("no group " + name + " in " + file_of(loc));
  return g;
}

bool exists(hid_t loc, const std::string& path) {
  quiet();
  std::string partial;
  std::size_t pos = 0;
  if (!path.empty() && path[0] == '/') { partial = "/"; pos = 1; }
  while (pos <= path.size()) {
    std::size_t next = path.find('/', pos);
    std::string part = path.substr(pos, next == std::string::npos ? std::string::npos : next - pos);
    if (!part.empty()) {
      partial += (partial.empty() || partial.back() == '/' ? "" : "/") + part;
      if (H5Lexists(loc, partial.c_str(), H5P_DEFAULT) <= 0) return false;
    }
    if (next == std::string::npos) break;
    pos = next + 1;
  }
  return true;
}

void remove(hid_t loc, const std::string& path) {
  quiet();
  if (H5Ldelete(loc, path.c_str(), H5P_DEFAULT) < 0) fail("cannot remove " + path + " in " + file_of(loc));
}

std::vector<std::string> list(hid_t loc, const std::string& group) {
  Id g = open_group(loc, group);
  H5G_info_t info;
  if (H5Gget_info(g, &info) < 0) fail("cannot list " + group);
  std::vector<std::string> out;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    char buf[512];
    ssize_t n = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, buf, sizeof buf, H5P_DEFAULT);
    if (n > 0) out.emplace_back(buf, static_cast<std::size_t>(n));
  }
  return out;
}

void write_attr(hid_t obj, const std::string& name, const std::string& value) {
  quiet();
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  Id t = string_type(value.size());
  Id space(H5Screate(H5S_SCALAR));
  Id a(H5Acreate2(obj, name.c_str(), t, space, H5P_DEFAULT, H5P_DEFAULT));
  const std::string buf = value.empty() ? std::string(1, '\0') : value;
  if (!a.valid() || H5Awrite(a, t, buf.data()) < 0) fail("cannot write attribute " + name + " in " + file_of(obj));
}
void write_attr(hid_t obj, const std::string& name, double value) { write_scalar_attr(obj, name, value); }
void write_attr(hid_t obj, const std::string& name, std::int64_t value) { write_scalar_attr(obj, name, value); }
void write_attr(hid_t obj, const std::string& name, std::uint64_t value) { write_scalar_attr(obj, name, value); }

bool has_attr(hid_t obj, const std::string& name) {
  quiet();
  return H5Aexists(obj, name.c_str()) > 0;
}

std::string read_attr_string(hid_t obj, const std::string& name) {
  quiet();
  Id a(H5Aopen(obj, name.c_str(), H5P_DEFAULT));
  if (!a.valid()) fail("no attribute " + name + " in " + file_of(obj));
  Id t(H5Aget_type(a));
  if (H5Tget_class(t) != H5T_STRING) fail("attribute " + name + " is not a string");
  if (H5Tis_variable_str(t) > 0) {
    char* s = nullptr;
    Id mt(H5Tcopy(H5T_C_S1));
    H5Tset_size(mt, H5T_VARIABLE);
    if (H5Aread(a, mt, &s) < 0) fail("cannot read attribute " + name);
    std::string out = s ? s : "";
    H5free_memory(s);
    return out;
  }
  const std::size_t n = H5Tget_size(t);
  std::string buf(n, '\0');
  if (H5Aread(a, t, buf.data()) < 0) fail("cannot read attribute " + name);
  buf.resize(std::strlen(buf.c_str()) < n ? std::strlen(buf.c_str()) : n);
  return buf;
}
double read_attr_double(hid_t obj, const std::string& name) { return read_scalar_attr<double>(obj, name); }
std::int64_t read_attr_int(hid_t obj, const std::string& name) { return read_scalar_attr<std::int64_t>(obj, name); }
std::uint64_t read_attr_uint(hid_t obj, const std::string& name) { return read_scalar_attr<std::uint64_t>(obj, name); }

template <class T>
void write_dataset(hid_t loc, const std::string& name, const T* data, const std::vector<hsize_t>& dims,
                   Storage storage) {
  quiet();
  if (H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0) H5Ldelete(loc, name.c_str(), H5P_DEFAULT);
  hsize_t n = 1;
  for (hsize_t x : dims) n *= x;
  Id space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  Id dcpl(H5Pcreate(H5P_DATASET_CREATE));
  // One chunk holding the whole dataset (an empty one stays contiguous: a chunk cannot be empty). Shuffle
  // groups the bytes of equal significance, which is what lets deflate shrink float64 state.
  if (storage == Storage::packed && n > 0) {
    if (H5Pset_chunk(dcpl, static_cast<int>(dims.size()), dims.data()) < 0 || H5Pset_fletcher32(dcpl) < 0 ||
        H5Pset_shuffle(dcpl) < 0 || H5Pset_deflate(dcpl, 4) < 0)
      fail("cannot set up packed storage for dataset " + name + " in " + file_of(loc));
  }
  Id d(H5Dcreate2(loc, name.c_str(), file_type<T>(), space, H5P_DEFAULT, dcpl, H5P_DEFAULT));
  if (!d.valid()) fail("cannot create dataset " + name + " in " + file_of(loc));
  if (n > 0 && H5Dwrite(d, mem_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail("cannot write dataset " + name + " in " + file_of(loc));
}

template <class T>
std::vector<T> read_dataset(hid_t loc, const std::string& name, std::vector<hsize_t>* dims) {
  quiet();
  Id d(H5Dopen2(loc, name.c_str(), H5P_DEFAULT));
  if (!d.valid()) fail("no dataset " + name + " in " + file_of(loc));
  Id space(H5Dget_space(d));
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dd(static_cast<std::size_t>(rank > 0 ? rank : 0));
  if (rank > 0) H5Sget_simple_extent_dims(space, dd.data(), nullptr);
  hsize_t n = 1;
  for (hsize_t x : dd) n *= x;
  std::vector<T> out(static_cast<std::size_t>(n));
  if (n > 0 && H5Dread(d, mem_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) {
    Id dcpl(H5Dget_create_plist(d));
    unsigned flags = 0;
    std::size_t nelmts = 0;
    const bool checked = dcpl.valid() && H5Pget_filter_by_id2(dcpl, H5Z_FILTER_FLETCHER32, &flags, &nelmts, nullptr,
                                                              0, nullptr, nullptr) >= 0;
    fail("cannot read dataset " + name + " in " + file_of(loc) +
         (checked ? ": its checksum or compressed data is damaged" : ""));
  }
  if (dims) *dims = dd;
  return out;
}

template void write_dataset<double>(hid_t, const std::string&, const double*, const std::vector<hsize_t>&, Storage);
template void write_dataset<std::int32_t>(hid_t, const std::string&, const std::int32_t*, const std::vector<hsize_t>&, Storage);
template void write_dataset<std::int64_t>(hid_t, const std::string&, const std::int64_t*, const std::vector<hsize_t>&, Storage);
template void write_dataset<std::uint8_t>(hid_t, const std::string&, const std::uint8_t*, const std::vector<hsize_t>&, Storage);
template void write_dataset<std::uint64_t>(hid_t, const std::string&, const std::uint64_t*, const std::vector<hsize_t>&, Storage);
template std::vector<double> read_dataset<double>(hid_t, const std::string&, std::vector<hsize_t>*);
template std::vector<std::int32_t> read_dataset<std::int32_t>(hid_t, const std::string&, std::vector<hsize_t>*);
template std::vector<std::int64_t> read_dataset<std::int64_t>(hid_t, const std::string&, std::vector<hsize_t>*);
template std::vector<std::uint8_t> read_dataset<std::uint8_t>(hid_t, const std::string&, std::vector<hsize_t>*);
template std::vector<std::uint64_t> read_dataset<std::uint64_t>(hid_t, const std::string&, std::vector<hsize_t>*);

void write_string_dataset(hid_t loc, const std::string& name, const std::string& value) {
  quiet();
  if (H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0) H5Ldelete(loc, name.c_str(), H5P_DEFAULT);
  Id t = string_type(value.size());
  Id space(H5Screate(H5S_SCALAR));
  Id d(H5Dcreate2(loc, name.c_str(), t, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  const std::string buf = value.empty() ? std::string(1, '\0') : value;
  if (!d.valid() || H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
    fail("cannot write dataset " + name + " in " + file_of(loc));
}

std::string read_string_dataset(hid_t loc, const std::string& name) {
  quiet();
  Id d(H5Dopen2(loc, name.c_str(), H5P_DEFAULT));
  if (!d.valid()) fail("no dataset " + name + " in " + file_of(loc));
  Id t(H5Dget_type(d));
  const std::size_t n = H5Tget_size(t);
  std::string buf(n, '\0');
  if (H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0) fail("cannot read dataset " + name);
  buf.resize(std::strlen(buf.c_str()) < n ? std::strlen(buf.c_str()) : n);
  return buf;
}

std::string library_version() {
  unsigned maj = 0, min = 0, rel = 0;
  H5get_libversion(&maj, &min, &rel);
  return "HDF5 " + std::to_string(maj) + "." + std::to_string(min) + "." + std::to_string(rel);
}

}  // namespace ridgedem::io::h5
