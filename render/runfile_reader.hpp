#pragma once
// Reading what the renderer needs from a run file (run.h5, format_version 1).
//
// Built on the shared run-file library (solver/runfile/: RunReader and the h5 helpers);
// callers get plain structs and never see HDF5. Every failure is an InputError that names
// the file and the group, dataset or attribute at fault.

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace pendular::render {

// /snapshots/<name>: SI units as in the file.
struct Snapshot {
  std::string name;
  std::int64_t step = 0;
  double time = 0.0; // s
  std::string stage;

  std::vector<std::array<double, 3>> position; // m
  std::vector<double> radius;                  // m
  std::vector<std::array<double, 3>> velocity; // m/s
  std::array<double, 3> box_min{}, box_max{};  // m, inner faces of the walls

  std::vector<std::array<int, 2>> contact_pair;
  std::vector<double> contact_normal_force; // N, compressive positive

  bool wet = false; // meniscus_* datasets present
  std::vector<std::array<int, 2>> meniscus_pair;
  std::vector<double> meniscus_volume;     // m^3
  std::vector<double> meniscus_force;      // N, attractive magnitude
  std::vector<double> meniscus_delta1_deg; // filling angle on the smaller sphere
  std::vector<double> meniscus_delta2_deg; // filling angle on the larger sphere
  std::vector<std::uint8_t> meniscus_fused;
};

// /series: equal-length 1-D columns, read as float64 whatever their stored type.
struct Series {
  std::map<std::string, std::vector<double>> columns;
  std::size_t rows = 0;
  std::string source; // file name, for messages
  // /stages: index (the `stage` column's value) -> name, e.g. 3 -> "triaxial". A failed or
  // running run has no group for the stage that had not ended, so its index is absent.
  std::map<int, std::string> stage_names;

  bool has(const std::string& name) const { return columns.count(name) != 0; }
  // Throws InputError naming the column and the columns that exist.
  const std::vector<double>& column(const std::string& name) const;
};

// Snapshot names ordered by their `step` attribute.
std::vector<std::string> list_snapshots(const std::filesystem::path& run_file);
// The snapshot with the largest step.
std::string last_snapshot_name(const std::filesystem::path& run_file);
Snapshot read_snapshot(const std::filesystem::path& run_file, const std::string& name);
Series read_series(const std::filesystem::path& run_file);

} // namespace pendular::render
