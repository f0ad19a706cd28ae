#include "runfile/h5file.hpp"

namespace pendular::h5 {

namespace {
// The system's reason for the failure on HDF5's error stack (its low-level I/O layer
// records "error message = '<strerror>'"), or "" when there is none.
herr_t find_reason(unsigned, const H5E_error2_t* e, void* out) {
  const std::string desc = e->desc ? e->desc : "";
  const std::string key = "error message = '";
  const std::size_t at = desc.find(key);
  if (at == std::string::npos) return 0;
  const std::size_t from = at + key.size();
  *static_cast<std::string*>(out) = desc.substr(from, desc.find('\'', from) - from);
  return 1; // stop the walk
}

std::string file_name(hid_t obj) {
  if (obj < 0) return "";
  ssize_t len;
  H5E_BEGIN_TRY {
    len = H5Fget_name(obj, nullptr, 0);
  }
  H5E_END_TRY;
  if (len <= 0) return "";
  std::string name(static_cast<std::size_t>(len), '\0');
  H5Fget_name(obj, name.data(), static_cast<std::size_t>(len) + 1);
  return name;
}

// The reason on HDF5's error stack, read before any other HDF5 call (each clears it).
std::string reason_on_stack() {
  std::string reason;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, find_reason, &reason);
  return reason;
}

// "HDF5: <what> failed[ in '<file>'][: <reason>]".
[[noreturn]] void fail(const std::string& what, const std::string& file,
                       const std::string& reason) {
  throw Error("HDF5: " + what + " failed" + (file.empty() ? "" : " in '" + file + "'") +
                  (reason.empty() ? "" : ": " + reason),
              file);
}
[[noreturn]] void fail(const std::string& what, const std::string& file) {
  fail(what, file, reason_on_stack());
}
// `obj`: any identifier in the file, which the message then names.
[[noreturn]] void fail(const std::string& what, hid_t obj) {
  const std::string reason = reason_on_stack();
  fail(what, file_name(obj), reason);
}
void check(herr_t status, const std::string& what, hid_t obj = H5I_INVALID_HID) {
  if (status < 0) fail(what, obj);
}
hid_t checked(hid_t id, const std::string& what, hid_t obj = H5I_INVALID_HID) {
  if (id < 0) fail(what, obj);
  return id;
}
} // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

void Handle::reset() {
  if (id_ >= 0 && close_) close_(id_);
  id_ = H5I_INVALID_HID;
}

File File::create(const std::string& path) {
  File f;
  f.path_ = path;
  f.file_ = Handle(
      checked(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), "create " + path),
      H5Fclose);
  return f;
}

File File::open_read(const std::string& path) {
  File f;
  f.path_ = path;
  hid_t id;
  H5E_BEGIN_TRY {
    id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  }
  H5E_END_TRY;
  if (id < 0) throw Error("cannot open HDF5 file '" + path + "' (missing or not HDF5)");
  f.file_ = Handle(id, H5Fclose);
  return f;
}

File File::open_rw(const std::string& path) {
  File f;
  f.path_ = path;
  f.file_ =
      Handle(checked(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), "open " + path), H5Fclose);
  return f;
}

void File::flush() {
  if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0) fail("flush", path_);
}

void File::close() {
  if (!file_.valid()) return;
  // Objects still open in the file would keep it open after H5Fclose (HDF5's default
  // "weak" close): refuse, so that a caller never renames a file HDF5 has not written out.
  const ssize_t open_objects = H5Fget_obj_count(file_.get(), H5F_OBJ_ALL | H5F_OBJ_LOCAL);
  if (open_objects != 1)
    throw Error("HDF5: close " + path_ + " with " + std::to_string(open_objects - 1) +
                " object(s) still open");
  // Released first: a failed close must not be retried by the destructor.
  if (H5Fclose(file_.release()) < 0) fail("close", path_);
}

bool readable(const std::string& path, const std::string& object, const std::string& attr) {
  hid_t id;
  H5E_BEGIN_TRY {
    id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  }
  H5E_END_TRY;
  if (id < 0) return false;
  htri_t has;
  H5E_BEGIN_TRY {
    has = H5Aexists_by_name(id, object.c_str(), attr.c_str(), H5P_DEFAULT);
  }
  H5E_END_TRY;
  return H5Fclose(id) >= 0 && has > 0;
}

void skip_library_shutdown() {
  H5dont_atexit();
}

QuietErrors::QuietErrors() {
  H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

QuietErrors::~QuietErrors() {
  H5Eset_auto2(H5E_DEFAULT, func_, data_);
}

bool exists(hid_t loc, const std::string& path) {
  // Walk the path so that a missing parent is "absent", not an error.
  std::string partial;
  std::size_t pos = 0;
  if (!path.empty() && path[0] == '/') {
    partial = "/";
    pos = 1;
  }
  while (pos <= path.size()) {
    const std::size_t next = path.find('/', pos);
    const std::string part =
        path.substr(pos, next == std::string::npos ? std::string::npos : next - pos);
    if (!part.empty()) {
      partial += (partial.empty() || partial.back() == '/') ? part : "/" + part;
      htri_t ok;
      H5E_BEGIN_TRY {
        ok = H5Lexists(loc, partial.c_str(), H5P_DEFAULT);
      }
      H5E_END_TRY;
      if (ok <= 0) return false;
    }
    if (next == std::string::npos) break;
    pos = next + 1;
  }
  return true;
}

Handle group(hid_t file, const std::string& path, bool create) {
  if (path == "/")
    return Handle(checked(H5Gopen2(file, "/", H5P_DEFAULT), "open group /"), H5Gclose);
  if (exists(file, path))
    return Handle(checked(H5Gopen2(file, path.c_str(), H5P_DEFAULT), "open group " + path),
                  H5Gclose);
  if (!create) throw Error("missing HDF5 group '" + path + "'");
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  return Handle(checked(H5Gcreate2(file, path.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT),
                        "create group " + path, file),
                H5Gclose);
}

std::vector<std::string> children(hid_t file, const std::string& group_path) {
  std::vector<std::string> names;
  if (!exists(file, group_path) && group_path != "/") return names;
  Handle g = group(file, group_path, false);
  H5G_info_t info;
  check(H5Gget_info(g.get(), &info), "group info " + group_path);
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t len =
        H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    std::string name(static_cast<std::size_t>(len), '\0');
    H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), len + 1,
                       H5P_DEFAULT);
    names.push_back(name);
  }
  return names;
}

namespace {
void replace_attr(hid_t obj, const std::string& name) {
  if (H5Aexists(obj, name.c_str()) > 0)
    check(H5Adelete(obj, name.c_str()), "delete attribute " + name, obj);
}
} // namespace

void write_attr(hid_t obj, const std::string& name, const std::string& value) {
  replace_attr(obj, name);
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), value.empty() ? 1 : value.size());
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(
      checked(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
              "attribute " + name, obj),
      H5Aclose);
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  check(H5Awrite(attr.get(), type.get(), padded.data()), "write attribute " + name, obj);
}

void write_attr(hid_t obj, const std::string& name, double value) {
  replace_attr(obj, name);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(
      checked(H5Acreate2(obj, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
              "attribute " + name, obj),
      H5Aclose);
  check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &value), "write attribute " + name, obj);
}

void write_attr(hid_t obj, const std::string& name, std::int64_t value) {
  replace_attr(obj, name);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(
      checked(H5Acreate2(obj, name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
              "attribute " + name, obj),
      H5Aclose);
  check(H5Awrite(attr.get(), H5T_NATIVE_INT64, &value), "write attribute " + name, obj);
}

bool has_attr(hid_t obj, const std::string& name) {
  return H5Aexists(obj, name.c_str()) > 0;
}

namespace {
Handle open_attr(hid_t obj, const std::string& name) {
  if (!has_attr(obj, name)) throw Error("missing HDF5 attribute '" + name + "'");
  return Handle(checked(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "open attribute " + name),
                H5Aclose);
}

// An attribute read into one value must hold one value of that kind: H5Aread writes every
// element of the attribute, so an array read into a scalar would overrun it.
Handle open_single_attr(hid_t obj, const std::string& name, H5T_class_t a, H5T_class_t b,
                        const char* kind) {
  Handle attr = open_attr(obj, name);
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n != 1)
    throw Error("attribute '" + name + "' holds " + std::to_string(n) + " values: allowed: one " +
                kind);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  const H5T_class_t c = H5Tget_class(type.get());
  if (c != a && c != b) throw Error("attribute '" + name + "' is not " + kind);
  return attr;
}
} // namespace

std::string read_attr_string(hid_t obj, const std::string& name) {
  Handle attr = open_single_attr(obj, name, H5T_STRING, H5T_STRING, "a string");
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  if (H5Tis_variable_str(type.get()) > 0) {
    char* s = nullptr;
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), H5Tget_cset(type.get())); // HDF5 does not convert ASCII <-> UTF-8
    check(H5Aread(attr.get(), mem.get(), &s), "read attribute " + name);
    std::string out = s ? s : "";
    H5free_memory(s);
    return out;
  }
  const std::size_t size = H5Tget_size(type.get());
  std::string out(size, '\0');
  check(H5Aread(attr.get(), type.get(), out.data()), "read attribute " + name);
  out.resize(out.find('\0') == std::string::npos ? size : out.find('\0'));
  return out;
}

double read_attr_double(hid_t obj, const std::string& name) {
  Handle attr = open_single_attr(obj, name, H5T_FLOAT, H5T_INTEGER, "a number");
  double v = 0;
  check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v), "read attribute " + name);
  return v;
}

std::int64_t read_attr_int(hid_t obj, const std::string& name) {
  Handle attr = open_single_attr(obj, name, H5T_INTEGER, H5T_INTEGER, "an integer");
  std::int64_t v = 0;
  check(H5Aread(attr.get(), H5T_NATIVE_INT64, &v), "read attribute " + name);
  return v;
}

namespace {
void write_any(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
               const void* data, std::vector<hsize_t> dims) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  Handle dset(checked(H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT,
                                 H5P_DEFAULT, H5P_DEFAULT),
                      "create dataset " + name, loc),
              H5Dclose);
  hsize_t count = 1;
  for (hsize_t d : dims) count *= d;
  if (count > 0)
    check(H5Dwrite(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
          "write dataset " + name, loc);
  // Checked: HDF5 may hold the data in its sieve buffer until the dataset is closed.
  check(H5Dclose(dset.release()), "close dataset " + name, loc);
}

template <class T>
std::vector<T> read_any(hid_t loc, const std::string& name, hid_t mem_type,
                        std::vector<hsize_t>* dims) {
  if (!exists(loc, name)) throw Error("missing HDF5 dataset '" + name + "'");
  Handle dset(checked(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "open dataset " + name), H5Dclose);
  Handle space(H5Dget_space(dset.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> d(static_cast<std::size_t>(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space.get(), d.data(), nullptr);
  hsize_t count = 1;
  for (hsize_t x : d) count *= x;
  std::vector<T> out(count);
  if (count > 0)
    check(H5Dread(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()),
          "read dataset " + name);
  if (dims) *dims = d;
  return out;
}
} // namespace

void write_dataset(hid_t loc, const std::string& name, const double* data,
                   std::vector<hsize_t> dims) {
  write_any(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, std::move(dims));
}
void write_dataset(hid_t loc, const std::string& name, const std::int32_t* data,
                   std::vector<hsize_t> dims) {
  write_any(loc, name, H5T_STD_I32LE, H5T_NATIVE_INT32, data, std::move(dims));
}
void write_dataset(hid_t loc, const std::string& name, const std::int64_t* data,
                   std::vector<hsize_t> dims) {
  write_any(loc, name, H5T_STD_I64LE, H5T_NATIVE_INT64, data, std::move(dims));
}
void write_dataset(hid_t loc, const std::string& name, const std::uint8_t* data,
                   std::vector<hsize_t> dims) {
  write_any(loc, name, H5T_STD_U8LE, H5T_NATIVE_UINT8, data, std::move(dims));
}

std::vector<double> read_doubles(hid_t loc, const std::string& name, std::vector<hsize_t>* dims) {
  return read_any<double>(loc, name, H5T_NATIVE_DOUBLE, dims);
}
std::vector<std::int64_t> read_ints(hid_t loc, const std::string& name,
                                    std::vector<hsize_t>* dims) {
  return read_any<std::int64_t>(loc, name, H5T_NATIVE_INT64, dims);
}

Column::Column(hid_t loc, const std::string& name, const std::string& units) {
  hsize_t dims = 0, maxdims = H5S_UNLIMITED, chunk = 256;
  Handle space(H5Screate_simple(1, &dims, &maxdims), H5Sclose);
  Handle plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_chunk(plist.get(), 1, &chunk);
  dataset_ = Handle(checked(H5Dcreate2(loc, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                       plist.get(), H5P_DEFAULT),
                            "create column " + name, loc),
                    H5Dclose);
  write_attr(dataset_.get(), "units", units);
}

void Column::append(double value) {
  const hsize_t new_size = size_ + 1;
  check(H5Dset_extent(dataset_.get(), &new_size), "extend column", dataset_.get());
  Handle space(H5Dget_space(dataset_.get()), H5Sclose);
  const hsize_t start = size_, count = 1;
  H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr);
  Handle mem(H5Screate_simple(1, &count, nullptr), H5Sclose);
  check(H5Dwrite(dataset_.get(), H5T_NATIVE_DOUBLE, mem.get(), space.get(), H5P_DEFAULT, &value),
        "append column", dataset_.get());
  size_ = new_size;
}

} // namespace pendular::h5
