#include "runfile/run_writer.hpp"
#include "runfile/schema.hpp"
#include <cstdio>
#include <filesystem>

namespace pendular::runfile {

RunWriter::RunWriter(std::string final_path)
    : final_path_(std::move(final_path)), part_path_(final_path_ + ".part") {
  file_ = h5::File::create(part_path_);
  try {
    root_ = h5::group(file_.id(), "/", false);
    h5::write_attr(root(), "format_version", kFormatVersion);
    h5::write_attr(root(), "status", kStatusRunning);
  } catch (...) {
    discard();
    throw;
  }
}

RunWriter::~RunWriter() {
  if (!finished_) {
    try {
      finish(kStatusFailed, "run ended without finishing its run file");
    } catch (...) {
    }
  }
}

void RunWriter::declare_series(const std::vector<ColumnSpec>& columns) {
  if (!columns_.empty()) throw h5::Error("series columns declared twice");
  column_specs_ = columns;
  series_ = h5::group(file_.id(), kSeriesGroup, true);
  for (const ColumnSpec& c : columns) columns_.emplace_back(series_.get(), c.name, c.units);
}

void RunWriter::append_series(const std::vector<double>& row) {
  if (row.size() != columns_.size()) throw h5::Error("series row has the wrong number of values");
  for (std::size_t k = 0; k < row.size(); ++k) columns_[k].append(row[k]);
}

h5::Handle RunWriter::stage_group(int index, const std::string& name) {
  char prefix[16];
  std::snprintf(prefix, sizeof prefix, "%02d_", index);
  return h5::group(file_.id(), std::string(kStagesGroup) + "/" + prefix + name, true);
}

h5::Handle RunWriter::new_snapshot(const std::string& label) {
  char prefix[16];
  std::snprintf(prefix, sizeof prefix, "%04d_", snapshots_++);
  return h5::group(file_.id(), std::string(kSnapshotsGroup) + "/" + prefix + label, true);
}

std::string RunWriter::failed_path(const std::string& final_path) {
  const std::filesystem::path p(final_path);
  return (p.parent_path() / (p.stem().string() + ".failed" + p.extension().string())).string();
}

void RunWriter::close_handles() {
  series_.reset();
  columns_.clear();
  root_.reset();
}

std::string RunWriter::finish(const std::string& status, const std::string& message) {
  finished_ = true;
  const std::string target = status == kStatusFailed ? failed_path(final_path_) : final_path_;
  try {
    h5::write_attr(root(), "status", status);
    if (!message.empty()) h5::write_attr(root(), "message", message);
    // The series' chunks wait in HDF5's caches: written (and checked) here, not at the
    // unchecked close of their datasets.
    file_.flush();
    close_handles();
    file_.close();
    // Closed without error is not yet complete: it must open again and hold its status.
    if (!h5::readable(part_path_, "/", "status"))
      throw h5::Error("'" + part_path_ + "' does not read back as HDF5 after closing", part_path_);
    std::filesystem::rename(part_path_, target);
  } catch (...) {
    discard();
    throw;
  }
  return target;
}

void RunWriter::discard() noexcept {
  finished_ = true;
  close_handles();
  try {
    file_.close();
  } catch (...) { // a file that cannot be closed is removed all the same
  }
  std::error_code ec;
  std::filesystem::remove(part_path_, ec);
}

} // namespace pendular::runfile
