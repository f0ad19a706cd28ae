#pragma once
// Writes small run.h5 files with the HDF5 C API, in the layout the solver writes
// (root @format_version and @status = "completed", /snapshots/<name>, /series with step,
// time and stage columns added when absent, a /stages group per stage index), so that the
// renderer's tests do not depend on the solver. `stage_names` names the stage groups by
// index (default "triaxial"); an entry whose index has no series row still gets its group,
// as a stage that records no row (save_state) has one.

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace pendular::render::test {

struct FixtureSnapshot {
  std::string name = "s0";
  std::int64_t step = 0;
  double time = 0.0;
  std::string stage = "triaxial";
  std::vector<std::array<double, 3>> position;
  std::vector<double> radius;
  std::array<double, 3> box_min{}, box_max{};
  std::vector<std::array<int, 2>> contact_pair;
  std::vector<double> contact_normal_force;
  bool wet = false;
  std::vector<std::array<int, 2>> meniscus_pair;
  std::vector<double> meniscus_volume, meniscus_force, meniscus_delta1_deg, meniscus_delta2_deg;
  std::vector<std::uint8_t> meniscus_fused;
  std::set<std::string> omit; // dataset names to leave out (to test missing datasets)
};

void write_run_file(const std::filesystem::path& file,
                    const std::vector<FixtureSnapshot>& snapshots,
                    const std::map<std::string, std::vector<double>>& series = {},
                    long format_version = 1, const std::map<int, std::string>& stage_names = {});

// Three grains of radius 2.5e-5 m on the x axis at x = 0, 1e-4, 2e-4 m (surface gaps of
// 5e-5 m: a drying-branch picture), with two menisci: (0,1) weak (1e-6 N) and thin,
// (1,2) strong (9e-6 N) and thicker. Box [-5e-5, 2.5e-4] x [-5e-5, 5e-5]^2 m. No contacts.
FixtureSnapshot two_bridge_snapshot();

// A fresh empty directory under the system temp dir, unique per test.
std::filesystem::path fresh_directory(const std::string& name);

} // namespace pendular::render::test
