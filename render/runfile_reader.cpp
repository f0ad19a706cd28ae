#include "runfile_reader.hpp"

#include "errors.hpp"

#include "runfile/h5file.hpp"
#include "runfile/run_reader.hpp"
#include "runfile/schema.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>

namespace pendular::render {

namespace {

namespace fs = std::filesystem;
using runfile::RunReader;

[[noreturn]] void fail(const fs::path& file, const std::string& what) {
  throw InputError(file.string() + ": " + what);
}

// Runs `read`; an h5::Error becomes an InputError saying `what` (which names the group,
// dataset or attribute) with the library's reason in parentheses.
template <typename F> auto mapped(const fs::path& file, const std::string& what, F&& read) {
  try {
    return read();
  } catch (const h5::Error& e) {
    fail(file, what + " (" + e.what() + ")");
  }
}

// Opens the file; RunReader checks the root attributes (format_version, status).
RunReader open_run_file(const fs::path& file) {
  if (!fs::exists(file)) fail(file, "no such file");
  try {
    return RunReader(file.string());
  } catch (const runfile::FormatVersionError& e) {
    fail(file, "format_version " + std::to_string(e.found) +
                   " is not supported (this reader knows " +
                   std::to_string(runfile::kFormatVersion) + ")");
  } catch (const h5::Error& e) { // names the file, the attribute and what was expected
    throw InputError(e.what());
  }
}

// Group `path` (absolute) of the run file.
h5::Handle open_group(const fs::path& file, const RunReader& run, const std::string& path) {
  if (!h5::exists(run.file(), path)) fail(file, "group " + path + " is missing");
  return mapped(file, path + " is not a group", [&] { return h5::group(run.file(), path, false); });
}

// Dataset `name` of group `g` (at `where`), row-major, as T (double or std::int64_t,
// converted from whatever is stored), checked to have `cols` columns (cols == 0: 1-D).
// Returns the row count through `rows`.
template <typename T>
std::vector<T> read_dataset(const fs::path& file, hid_t g, const std::string& where,
                            const std::string& name, std::size_t cols, std::size_t& rows) {
  const std::string full = where + "/" + name;
  if (!h5::exists(g, name)) fail(file, "dataset " + full + " is missing");
  std::vector<hsize_t> dims;
  std::vector<T> out = mapped(file, "dataset " + full + " cannot be read as numbers", [&] {
    if constexpr (std::is_same_v<T, double>)
      return h5::read_doubles(g, name, &dims);
    else
      return h5::read_ints(g, name, &dims);
  });
  const bool shape_ok = cols == 0 ? dims.size() == 1 : dims.size() == 2 && dims[1] == cols;
  if (!shape_ok)
    fail(file, "dataset " + full + " has the wrong shape (expected " +
                   (cols == 0 ? std::string("1-D") : "N x " + std::to_string(cols)) + ")");
  rows = static_cast<std::size_t>(dims[0]);
  // A snapshot is a state the solver checked to be finite: anything else is a damaged file.
  if constexpr (std::is_same_v<T, double>)
    for (std::size_t i = 0; i < out.size(); ++i)
      if (!std::isfinite(out[i]))
        fail(file, "dataset " + full + " row " + std::to_string(cols ? i / cols : i) +
                       " is not finite (a snapshot holds finite values only)");
  return out;
}

std::vector<double> read_vector(const fs::path& file, hid_t g, const std::string& where,
                                const std::string& name, std::size_t expect_rows,
                                const std::string& expect_from) {
  std::size_t rows = 0;
  auto v = read_dataset<double>(file, g, where, name, 0, rows);
  if (rows != expect_rows)
    fail(file, "dataset " + where + "/" + name + " has " + std::to_string(rows) + " entries, " +
                   expect_from + " has " + std::to_string(expect_rows));
  return v;
}

std::vector<std::array<double, 3>> read_vec3(const fs::path& file, hid_t g,
                                             const std::string& where, const std::string& name) {
  std::size_t rows = 0;
  const auto flat = read_dataset<double>(file, g, where, name, 3, rows);
  std::vector<std::array<double, 3>> out(rows);
  for (std::size_t i = 0; i < rows; ++i) out[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return out;
}

// An N x 2 integer dataset of particle indices, each checked against `particles`.
std::vector<std::array<int, 2>> read_pairs(const fs::path& file, hid_t g, const std::string& where,
                                           const std::string& name, std::size_t particles) {
  std::size_t rows = 0;
  const auto flat = read_dataset<std::int64_t>(file, g, where, name, 2, rows);
  std::vector<std::array<int, 2>> out(rows);
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < 2; ++j) {
      const std::int64_t k = flat[2 * i + j];
      if (k < 0 || static_cast<std::uint64_t>(k) >= particles)
        fail(file, "dataset " + where + "/" + name + " row " + std::to_string(i) +
                       " refers to particle " + std::to_string(k) + " of " +
                       std::to_string(particles));
      out[i][j] = static_cast<int>(k);
    }
  return out;
}

std::array<double, 3> read_box_corner(const fs::path& file, hid_t g, const std::string& where,
                                      const std::string& name) {
  const auto v = read_vector(file, g, where, name, 3, "a box corner");
  return {v[0], v[1], v[2]};
}

// Attributes through the run-file library's checked readers (present, one value, the
// right kind); its refusals name the file and the attribute.
template <typename F> auto checked(F&& read) {
  try {
    return read();
  } catch (const h5::Error& e) {
    throw InputError(e.what());
  }
}

std::string snapshot_path(const std::string& name) {
  return std::string(runfile::kSnapshotsGroup) + "/" + name;
}

} // namespace

const std::vector<double>& Series::column(const std::string& name) const {
  const auto it = columns.find(name);
  if (it != columns.end()) return it->second;
  std::string known;
  for (const auto& [k, v] : columns) known += (known.empty() ? "" : ", ") + k;
  throw InputError(source + ": series column '" + name + "' does not exist (columns: " + known +
                   ")");
}

std::vector<std::string> list_snapshots(const fs::path& run_file) {
  h5::QuietErrors quiet;
  const RunReader run = open_run_file(run_file);
  open_group(run_file, run, runfile::kSnapshotsGroup);
  std::vector<std::pair<std::int64_t, std::string>> by_step;
  for (const auto& name : run.snapshots()) {
    h5::Handle s;
    try {
      s = run.snapshot(name);
    } catch (const h5::Error&) {
      continue; // not a group: not a snapshot
    }
    by_step.emplace_back(
        checked([&] { return run.int_attr(s.get(), snapshot_path(name), "step"); }), name);
  }
  std::sort(by_step.begin(), by_step.end());
  std::vector<std::string> names;
  for (auto& [step, name] : by_step) names.push_back(name);
  return names;
}

std::string last_snapshot_name(const fs::path& run_file) {
  const auto names = list_snapshots(run_file);
  if (names.empty()) fail(run_file, "group /snapshots holds no snapshot");
  return names.back();
}

Snapshot read_snapshot(const fs::path& run_file, const std::string& name) {
  h5::QuietErrors quiet;
  const RunReader run = open_run_file(run_file);
  const std::string where = snapshot_path(name);
  if (!h5::exists(run.file(), runfile::kSnapshotsGroup))
    fail(run_file, "group /snapshots is missing");
  if (!h5::exists(run.file(), where)) fail(run_file, "group " + where + " is missing");
  const h5::Handle group =
      mapped(run_file, where + " is not a group", [&] { return run.snapshot(name); });
  const hid_t g = group.get();

  Snapshot s;
  s.name = name;
  s.step = checked([&] { return run.int_attr(g, where, "step"); });
  s.time = checked([&] { return run.number_attr(g, where, "time"); });
  s.stage = checked([&] { return run.string_attr(g, where, "stage"); });

  s.position = read_vec3(run_file, g, where, "position");
  const std::size_t n = s.position.size();
  s.radius = read_vector(run_file, g, where, "radius", n, "position");
  s.velocity = read_vec3(run_file, g, where, "velocity");
  if (s.velocity.size() != n)
    fail(run_file, "dataset " + where + "/velocity and position differ in length");
  for (std::size_t i = 0; i < n; ++i)
    if (!(s.radius[i] > 0))
      fail(run_file,
           "dataset " + where + "/radius has a non-positive entry at " + std::to_string(i));
  s.box_min = read_box_corner(run_file, g, where, "box_min");
  s.box_max = read_box_corner(run_file, g, where, "box_max");

  s.contact_pair = read_pairs(run_file, g, where, "contact_pair", n);
  s.contact_normal_force = read_vector(run_file, g, where, "contact_normal_force",
                                       s.contact_pair.size(), "contact_pair");

  // Wet if any meniscus dataset exists; then all of them must.
  s.wet = h5::exists(g, "meniscus_pair");
  if (s.wet) {
    s.meniscus_pair = read_pairs(run_file, g, where, "meniscus_pair", n);
    const std::size_t k = s.meniscus_pair.size();
    s.meniscus_volume = read_vector(run_file, g, where, "meniscus_volume", k, "meniscus_pair");
    s.meniscus_force = read_vector(run_file, g, where, "meniscus_force", k, "meniscus_pair");
    s.meniscus_delta1_deg =
        read_vector(run_file, g, where, "meniscus_delta1_deg", k, "meniscus_pair");
    s.meniscus_delta2_deg =
        read_vector(run_file, g, where, "meniscus_delta2_deg", k, "meniscus_pair");
    std::size_t rows = 0;
    const auto fused = read_dataset<std::int64_t>(run_file, g, where, "meniscus_fused", 0, rows);
    if (rows != k)
      fail(run_file, "dataset " + where + "/meniscus_fused and meniscus_pair differ in length");
    s.meniscus_fused.assign(fused.begin(), fused.end()); // 0/1 flags, stored as uint8
  } else {
    for (const char* other : {"meniscus_volume", "meniscus_force", "meniscus_fused"})
      if (h5::exists(g, other))
        fail(run_file, "dataset " + where + "/" + other + " exists but " + where +
                           "/meniscus_pair is missing");
  }
  return s;
}

Series read_series(const fs::path& run_file) {
  h5::QuietErrors quiet;
  const RunReader run = open_run_file(run_file);
  // Checked by the run-file library: equal-length 1-D numeric columns, step/time/stage,
  // finite values in a finished run, stage indices naming a stage.
  runfile::Table t = checked([&] { return run.series_table(); });
  Series s;
  s.source = run_file.string();
  s.rows = t.rows;
  s.columns = std::move(t.columns);
  for (const runfile::StageRecord& r : checked([&] { return run.stage_records(); }))
    s.stage_names[r.index] = r.name;
  return s;
}

} // namespace pendular::render
