#pragma once
// A thin RAII layer over the HDF5 C API: files, groups, scalar/string attributes and
// n-dimensional datasets of doubles and integers. It knows nothing of pendular's schema
// (schema.hpp does); the writer, the reader and the solver's state file build on it.
#include <cstdint>
#include <hdf5.h>
#include <stdexcept>
#include <string>
#include <vector>

namespace pendular::h5 {

struct Error : std::runtime_error {
  explicit Error(const std::string& what, std::string file = "")
      : std::runtime_error(what), file(std::move(file)) {}
  std::string file; ///< the file a failed write was to, when known
};

/// Owns one HDF5 identifier and closes it with the matching H5*close.
class Handle {
public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle() { reset(); }
  void reset();
  /// Gives up ownership without closing (for a caller that closes and checks itself).
  hid_t release() noexcept {
    const hid_t id = id_;
    id_ = H5I_INVALID_HID;
    return id;
  }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

private:
  hid_t id_ = H5I_INVALID_HID;
  herr_t (*close_)(hid_t) = nullptr;
};

class File {
public:
  static File create(const std::string& path); // truncates
  static File open_read(const std::string& path);
  static File open_rw(const std::string& path);
  hid_t id() const { return file_.get(); }
  const std::string& path() const { return path_; }
  /// Both throw Error (naming the file and the system's reason, e.g. "No space left on
  /// device") when HDF5 reports a failure; after a failed close the file is not usable.
  void flush();
  void close();

private:
  Handle file_;
  std::string path_;
};

/// Silences HDF5's automatic error-stack printing while in scope (callers that report
/// failures themselves, in one line); restores the previous handler on exit.
class QuietErrors {
public:
  QuietErrors();
  ~QuietErrors();
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

/// Whether `path` opens as HDF5 and its object `object` has attribute `attr`: the check
/// that a file about to be given its final name is complete (HDF5 writes the superblock
/// and cached metadata last, at close).
bool readable(const std::string& path, const std::string& object, const std::string& attr);

/// Makes HDF5 skip its library shutdown at process exit. HDF5 1.10 leaves a file whose
/// flush failed (a full disk) half-closed, and the shutdown's forced close of it then
/// crashes (H5F__close_cb); every file this program writes is closed, checked, explicitly,
/// so nothing is left for the shutdown to do. Call before any other HDF5 call.
void skip_library_shutdown();

/// Opens group `path` (absolute), creating it and missing parents when `create`.
Handle group(hid_t file, const std::string& path, bool create);
bool exists(hid_t loc, const std::string& path);
std::vector<std::string> children(hid_t file, const std::string& group_path);

void write_attr(hid_t obj, const std::string& name, const std::string& value);
void write_attr(hid_t obj, const std::string& name, double value);
void write_attr(hid_t obj, const std::string& name, std::int64_t value);
inline void write_attr(hid_t obj, const std::string& name, int value) {
  write_attr(obj, name, std::int64_t(value));
}
inline void write_attr(hid_t obj, const std::string& name, const char* value) {
  write_attr(obj, name, std::string(value));
}
bool has_attr(hid_t obj, const std::string& name);
std::string read_attr_string(hid_t obj, const std::string& name);
double read_attr_double(hid_t obj, const std::string& name);
std::int64_t read_attr_int(hid_t obj, const std::string& name);

/// Writes a contiguous row-major dataset; dims = {rows} or {rows, cols}.
void write_dataset(hid_t loc, const std::string& name, const double* data,
                   std::vector<hsize_t> dims);
void write_dataset(hid_t loc, const std::string& name, const std::int32_t* data,
                   std::vector<hsize_t> dims);
void write_dataset(hid_t loc, const std::string& name, const std::int64_t* data,
                   std::vector<hsize_t> dims);
void write_dataset(hid_t loc, const std::string& name, const std::uint8_t* data,
                   std::vector<hsize_t> dims);

/// Reads a whole dataset as doubles (converting integers); dims returned in `dims`.
std::vector<double> read_doubles(hid_t loc, const std::string& name,
                                 std::vector<hsize_t>* dims = nullptr);
std::vector<std::int64_t> read_ints(hid_t loc, const std::string& name,
                                    std::vector<hsize_t>* dims = nullptr);

/// A 1-D extendible, chunked dataset of doubles that grows by appending values.
class Column {
public:
  Column() = default;
  Column(hid_t loc, const std::string& name, const std::string& units);
  void append(double value);
  hsize_t size() const { return size_; }

private:
  Handle dataset_;
  hsize_t size_ = 0;
};

} // namespace pendular::h5
