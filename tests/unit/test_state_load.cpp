// The state file's load path reads a state only whole: a dataset whose shape does not
// follow the particle count (radius) or the contact count (contact_pair) is refused naming
// the dataset, its shape and the shape required, instead of being read short (box_min of
// one value), padded (contact_normal_force) or skipped (an empty tangential_force, which
// would zero the shear history).
#include "io/state_file.hpp"
#include "runfile/h5file.hpp"
#include <filesystem>
#include <gtest/gtest.h>
#include <unistd.h>

using namespace pendular;
namespace fs = std::filesystem;

namespace {
// Three spheres in a row, two contacts with a shear history: a state small enough to
// rewrite dataset by dataset.
fs::path saved_state() {
  const fs::path d =
      fs::temp_directory_path() / ("pendular-state-load-" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  Simulation sim;
  for (int i = 0; i < 3; ++i) sim.particles.add(Vec3(1e-4 * (1 + i), 1e-4, 1e-4), 5.1e-5, 2600);
  for (int a = 0; a < 3; ++a) sim.walls.upper[a] = 5e-4;
  sim.contacts.replace_pairs({0, 1}, {1, 2}, 3);
  sim.contacts.friction[0].shear_force = Vec3(1e-6, 2e-6, 0);
  sim.contacts.friction[1].shear_force = Vec3(0, -3e-6, 4e-6);
  const fs::path p = d / "state.h5";
  io::save_state(sim, p.string());
  return p;
}

/// `original` with /state/NAME replaced by a dataset of shape `dims` (zeros).
fs::path with_dataset(const fs::path& original, const std::string& name,
                      std::vector<hsize_t> dims) {
  const fs::path p = original.parent_path() / ("bad-" + name + ".h5");
  fs::copy_file(original, p, fs::copy_options::overwrite_existing);
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t g = H5Gopen2(f, "/state", H5P_DEFAULT);
  H5Ldelete(g, name.c_str(), H5P_DEFAULT);
  hsize_t count = 1;
  for (hsize_t x : dims) count *= x;
  const std::vector<double> zeros(std::max<hsize_t>(count, 1), 0.0);
  h5::write_dataset(g, name, zeros.data(), dims);
  H5Gclose(g);
  H5Fclose(f);
  return p;
}

std::string load_error(const fs::path& p) {
  Simulation sim;
  try {
    io::load_state(sim, p.string());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}
} // namespace

TEST(StateLoad, WholeStateLoadsWithItsHistory) {
  const fs::path p = saved_state();
  Simulation sim;
  io::load_state(sim, p.string());
  ASSERT_EQ(sim.particles.size(), 3u);
  ASSERT_EQ(sim.contacts.size(), 2u);
  EXPECT_EQ(sim.contacts.friction[1].shear_force, Vec3(0, -3e-6, 4e-6)); // bit for bit
  fs::remove_all(p.parent_path());
}

TEST(StateLoad, RefusesDatasetsThatDoNotFollowTheCounts) {
  const fs::path p = saved_state();
  struct Case {
    std::string name;
    std::vector<hsize_t> dims;
    std::string shape, required;
  };
  const std::vector<Case> cases = {
      {"tangential_force", {0, 3}, "[0, 3]", "[2, 3]"}, // the history of 2 contacts emptied
      {"tangential_force", {0}, "[0]", "[2, 3]"},
      {"contact_normal_force", {1}, "[1]", "[2]"},
      {"box_min", {1}, "[1]", "[3]"},
      {"wall_stiffness_max", {2}, "[2]", "[3]"},
      {"angular_velocity", {2, 3}, "[2, 3]", "[3, 3]"},
      {"position", {9}, "[9]", "[3, 3]"},
      {"mass", {4}, "[4]", "[3]"},
      {"contact_pair", {4}, "[4]", "[M, 2]"},
      {"radius", {0}, "[0]", "[N]"},
  };
  for (const Case& c : cases) {
    const std::string e = load_error(with_dataset(p, c.name, c.dims));
    EXPECT_NE(e.find("/state/" + c.name + " has shape " + c.shape), std::string::npos)
        << c.name << ": " << e;
    EXPECT_NE(e.find(c.required), std::string::npos) << c.name << ": " << e;
  }
  fs::remove_all(p.parent_path());
}

TEST(StateLoad, RefusesPairsOutOfOrderOrRepeated) {
  const fs::path p = saved_state();
  const fs::path bad = p.parent_path() / "pairs.h5";
  fs::copy_file(p, bad);
  const hid_t f = H5Fopen(bad.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t g = H5Gopen2(f, "/state", H5P_DEFAULT);
  H5Ldelete(g, "contact_pair", H5P_DEFAULT);
  const std::int32_t repeated[4] = {0, 1, 0, 1};
  h5::write_dataset(g, "contact_pair", repeated, {2, 2});
  H5Gclose(g);
  H5Fclose(f);
  const std::string e = load_error(bad);
  EXPECT_NE(e.find("contact_pair row 1 (0, 1) is not a valid pair"), std::string::npos) << e;
  EXPECT_NE(e.find("each pair once"), std::string::npos) << e;
  fs::remove_all(p.parent_path());
}
