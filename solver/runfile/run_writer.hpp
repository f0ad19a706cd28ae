#pragma once
// Writes run.h5 atomically: everything goes to "<path>.part"; finish() closes it (checked),
// opens it again to see that it is complete, and only then renames it to <path> on
// success, or to "<dir>/run.failed.h5"-style "<stem>.failed.h5" on failure, so a file
// under a final name is always complete. When any of that fails, or the run ends with
// discard(), the .part file is removed and no final-named file is made. The .part file
// is flushed after each snapshot and stage so that it stays readable while the run goes on.
#include "runfile/h5file.hpp"
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace pendular::runfile {

struct ColumnSpec {
  std::string name;
  std::string units;
};

class RunWriter {
public:
  explicit RunWriter(std::string final_path);
  ~RunWriter();
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  hid_t root() const { return root_.get(); }
  void set_attr(const std::string& name, const std::string& v) { h5::write_attr(root(), name, v); }
  void set_attr(const std::string& name, double v) { h5::write_attr(root(), name, v); }
  void set_attr(const std::string& name, std::int64_t v) { h5::write_attr(root(), name, v); }

  /// Declares the series columns (once); rows then give one value per column, in order.
  void declare_series(const std::vector<ColumnSpec>& columns);
  void append_series(const std::vector<double>& row);
  const std::vector<ColumnSpec>& series_columns() const { return column_specs_; }

  /// Group /stages/<NN>_<name>, created on first use.
  h5::Handle stage_group(int index, const std::string& name);
  /// Group /snapshots/<NNNN>_<label>; caller writes datasets into it.
  h5::Handle new_snapshot(const std::string& label);
  int snapshot_count() const { return snapshots_; }

  void flush() { file_.flush(); }
  /// Sets status and moves the file to its final name (see above). Returns that name.
  /// Throws h5::Error (the .part file then removed) when the file cannot be completed.
  std::string finish(const std::string& status, const std::string& message = "");
  /// Abandons the run file (after a failed write to it): closes what it can, removes .part.
  void discard() noexcept;

  const std::string& final_path() const { return final_path_; }
  const std::string& part_path() const { return part_path_; }
  static std::string failed_path(const std::string& final_path);

private:
  void close_handles();

  std::string final_path_;
  std::string part_path_;
  h5::File file_;
  h5::Handle root_;
  std::vector<ColumnSpec> column_specs_;
  std::vector<h5::Column> columns_;
  h5::Handle series_;
  int snapshots_ = 0;
  bool finished_ = false;
};

} // namespace pendular::runfile
