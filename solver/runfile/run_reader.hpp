#pragma once
// Reads run.h5 files (any status) and checks what it reads against the schema
// (docs/post-processing.md, "What is checked in a run file"), so that no reader trusts a damaged or
// hand-made file: pendular-post and pendular-render read results only through the checked
// accessors (status, scene, series_table, suction_path, stage_records, *_attr).
//
// Checked, each refusal a SchemaError naming the file, the dataset or attribute and what
// was expected:
//   - root attributes: format_version (one integer, this build's version), status (a
//     string, one of running | completed | step_limit | failed); scene when asked for;
//   - a table (/series, /suction_path): a group of 1-D integer or float datasets, all of
//     one length, at least one row, with the columns step, time and stage (/suction_path:
//     step and stage); those finite in any file, stage an integer in 0..99; in a completed or
//     step_limit run every value of every column finite (the solver stops a run at the first
//     non-finite state, so such a value means a damaged file) and every stage index naming
//     a /stages group. A failed or running file may hold non-finite physics values and a
//     stage whose group is not written yet (a stage's group is written when it ends);
//   - /stages: groups named NN_name (two digits, distinct), each with the attributes name
//     (= the suffix), start_step, steps, threads (integers), simulated_time, wall_seconds
//     (finite numbers) and end (completed | step_limit); present in completed and
//     step_limit runs.
#include "runfile/h5file.hpp"
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace pendular::runfile {

/// A run file whose format_version this build does not read. An h5::Error, so that callers
/// that do not tell the cases apart catch it with the rest.
struct FormatVersionError : h5::Error {
  FormatVersionError(const std::string& what, std::int64_t found) : h5::Error(what), found(found) {}
  std::int64_t found; // the file's format_version
};

/// A run file whose content breaks the schema (see above). An h5::Error, like every failure
/// of the reader (callers map them all to "bad input").
struct SchemaError : h5::Error {
  using h5::Error::Error;
};

/// A group of equal-length 1-D numeric columns (/series, /suction_path), as checked.
struct Table {
  std::string file;                                   // path, for messages
  std::string group;                                  // e.g. "/series"
  std::map<std::string, std::vector<double>> columns; // every dataset, as float64
  std::size_t rows = 0;
  bool has(const std::string& name) const { return columns.count(name) != 0; }
  /// The column, or a SchemaError naming the file and the dataset when it is absent.
  const std::vector<double>& at(const std::string& name) const;
};

/// One /stages/<NN>_<name> group, as checked.
struct StageRecord {
  int index = 0;     // NN: the stage's place in the scene's list, the series' `stage` value
  std::string name;  // e.g. "triaxial"
  std::string group; // e.g. "/stages/03_triaxial"
  std::int64_t start_step = 0, steps = 0, threads = 0;
  double simulated_time = 0.0, wall_seconds = 0.0; // s
  std::string end;                                 // completed | step_limit
};

class RunReader {
public:
  explicit RunReader(const std::string& path);
  /// Takes over a file already opened with h5::File::open_read, for callers that report
  /// "not HDF5" apart from "not a run file".
  explicit RunReader(h5::File file);

  const std::string& path() const { return file_.path(); }
  std::int64_t format_version() const { return version_; }
  const std::string& status() const { return status_; }
  /// True for completed and step_limit runs: the ones whose values are all finite.
  bool finished() const;
  /// The root attribute `scene` (the effective scene, TOML).
  std::string scene() const;
  hid_t root() const { return root_.get(); }
  hid_t file() const { return file_.id(); }

  /// /series, checked (see above).
  Table series_table() const;
  /// /suction_path, checked as /series.
  Table suction_path() const;
  /// /stages in index order, checked (see above).
  std::vector<StageRecord> stage_records() const;

  /// Attribute `name` of `obj` (whose path `where` is used in messages): present, one
  /// value, of the right kind (an integer; an integer or a float; a string).
  std::int64_t int_attr(hid_t obj, const std::string& where, const std::string& name) const;
  double number_attr(hid_t obj, const std::string& where, const std::string& name) const;
  std::string string_attr(hid_t obj, const std::string& where, const std::string& name) const;

  // Unchecked access by name, for the solver's own tests of what it wrote.
  std::vector<std::string> series_columns() const;
  bool has_series(const std::string& column) const;
  std::vector<double> series(const std::string& column) const;
  std::vector<std::string> stages() const;    // names "NN_name", in order
  std::vector<std::string> snapshots() const; // names "NNNN_label", in order
  h5::Handle snapshot(const std::string& name) const;

private:
  /// The group's table; `identity` are the columns every row has, finite in any file.
  Table table(const std::string& group, const std::vector<std::string>& identity) const;
  [[noreturn]] void refuse(const std::string& what) const;
  /// `read()`, its h5::Error (a value HDF5 cannot convert) refused naming the attribute.
  template <typename F>
  auto read_or_refuse(const std::string& where, const std::string& name, F&& read) const {
    try {
      return read();
    } catch (const h5::Error& e) {
      refuse("attribute " + where + "@" + name + " cannot be read (" + e.what() + ")");
    }
  }

  h5::File file_;
  h5::Handle root_;
  std::int64_t version_ = 0;
  std::string status_;
};

} // namespace pendular::runfile
