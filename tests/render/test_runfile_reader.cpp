// The run-file reader: values come back as written, the snapshot order follows `step`, and
// every kind of bad file is refused with a message naming what is wrong.
#include "errors.hpp"
#include "runfile_fixture.hpp"
#include "runfile_reader.hpp"

#include <gtest/gtest.h>

#include <hdf5.h>

#include <cmath>
#include <fstream>
#include <limits>

using namespace pendular::render;
using namespace pendular::render::test;

namespace {

// Expects `f` to throw InputError whose message contains `needle`.
template <typename F> void expect_input_error(F f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no InputError; expected one mentioning '" << needle << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

} // namespace

// Written values (positions, radii, pairs, forces, attributes) must be read back exactly.
TEST(RunfileReader, ReadsTwoBridgeSnapshotBack) {
  const auto dir = fresh_directory("reader-values");
  write_run_file(dir / "run.h5", {two_bridge_snapshot()});
  const Snapshot s = read_snapshot(dir / "run.h5", "drying");
  EXPECT_EQ(s.step, 500);
  EXPECT_DOUBLE_EQ(s.time, 1e-3);
  EXPECT_EQ(s.stage, "drying");
  ASSERT_EQ(s.position.size(), 3u);
  EXPECT_DOUBLE_EQ(s.position[2][0], 2e-4);
  EXPECT_DOUBLE_EQ(s.radius[1], 2.5e-5);
  EXPECT_DOUBLE_EQ(s.box_max[0], 2.5e-4);
  ASSERT_TRUE(s.wet);
  ASSERT_EQ(s.meniscus_pair.size(), 2u);
  EXPECT_EQ(s.meniscus_pair[1][0], 1);
  EXPECT_EQ(s.meniscus_pair[1][1], 2);
  EXPECT_DOUBLE_EQ(s.meniscus_force[1], 9e-6);
  EXPECT_DOUBLE_EQ(s.meniscus_volume[0], 2e-16);
  EXPECT_TRUE(s.contact_pair.empty());
}

// A dry snapshot (no meniscus_* datasets) is valid and reads as not wet.
TEST(RunfileReader, DrySnapshotHasNoMenisci) {
  const auto dir = fresh_directory("reader-dry");
  auto dry = two_bridge_snapshot();
  dry.wet = false;
  dry.contact_pair = {{0, 1}};
  dry.contact_normal_force = {3e-5};
  write_run_file(dir / "run.h5", {dry});
  const Snapshot s = read_snapshot(dir / "run.h5", "drying");
  EXPECT_FALSE(s.wet);
  EXPECT_TRUE(s.meniscus_pair.empty());
  ASSERT_EQ(s.contact_pair.size(), 1u);
  EXPECT_DOUBLE_EQ(s.contact_normal_force[0], 3e-5);
}

// Names sort "a" < "b" but steps say b came first: --last must follow the steps.
TEST(RunfileReader, LastSnapshotIsTheLargestStep) {
  const auto dir = fresh_directory("reader-last");
  auto a = two_bridge_snapshot();
  a.name = "a";
  a.step = 900;
  auto b = two_bridge_snapshot();
  b.name = "b";
  b.step = 100;
  write_run_file(dir / "run.h5", {a, b});
  EXPECT_EQ(list_snapshots(dir / "run.h5"), (std::vector<std::string>{"b", "a"}));
  EXPECT_EQ(last_snapshot_name(dir / "run.h5"), "a");
}

TEST(RunfileReader, RefusesUnknownFormatVersion) {
  const auto dir = fresh_directory("reader-version");
  write_run_file(dir / "run.h5", {two_bridge_snapshot()}, {}, 2);
  expect_input_error([&] { read_snapshot(dir / "run.h5", "drying"); }, "format_version 2");
}

TEST(RunfileReader, MissingDatasetIsNamed) {
  const auto dir = fresh_directory("reader-missing");
  auto s = two_bridge_snapshot();
  s.omit = {"meniscus_force"};
  write_run_file(dir / "run.h5", {s});
  expect_input_error([&] { read_snapshot(dir / "run.h5", "drying"); },
                     "/snapshots/drying/meniscus_force");
}

TEST(RunfileReader, UnknownSnapshotIsNamed) {
  const auto dir = fresh_directory("reader-unknown");
  write_run_file(dir / "run.h5", {two_bridge_snapshot()});
  expect_input_error([&] { read_snapshot(dir / "run.h5", "wetting"); }, "/snapshots/wetting");
}

// A pair index beyond the particle count would make the renderer read out of bounds.
TEST(RunfileReader, OutOfRangePairIsRefused) {
  const auto dir = fresh_directory("reader-pair");
  auto s = two_bridge_snapshot();
  s.meniscus_pair[1] = {1, 7};
  write_run_file(dir / "run.h5", {s});
  expect_input_error([&] { read_snapshot(dir / "run.h5", "drying"); }, "particle 7 of 3");
}

// A snapshot holds a state the solver checked to be finite: a NaN centre or force is a
// damaged file, refused (it used to be handed to the picture).
TEST(RunfileReader, NonFiniteSnapshotValueIsRefused) {
  const auto dir = fresh_directory("reader-snapshot-nan");
  auto s = two_bridge_snapshot();
  s.position[1][2] = std::numeric_limits<double>::quiet_NaN();
  write_run_file(dir / "run.h5", {s});
  expect_input_error([&] { read_snapshot(dir / "run.h5", "drying"); },
                     "dataset /snapshots/drying/position row 1 is not finite");
  s = two_bridge_snapshot();
  s.meniscus_force[0] = std::numeric_limits<double>::infinity();
  write_run_file(dir / "run.h5", {s});
  expect_input_error([&] { read_snapshot(dir / "run.h5", "drying"); },
                     "dataset /snapshots/drying/meniscus_force row 0 is not finite");
}

TEST(RunfileReader, SeriesColumnsAndMissingColumn) {
  const auto dir = fresh_directory("reader-series");
  write_run_file(dir / "run.h5", {two_bridge_snapshot()},
                 {{"eps1", {0, 0.01, 0.02}}, {"q", {0, 5e4, 8e4}}});
  const Series s = read_series(dir / "run.h5");
  EXPECT_EQ(s.rows, 3u);
  EXPECT_DOUBLE_EQ(s.column("q")[2], 8e4);
  expect_input_error([&] { s.column("suction"); }, "'suction'");
}

TEST(RunfileReader, UnequalSeriesLengthsAreRefused) {
  const auto dir = fresh_directory("reader-ragged");
  write_run_file(dir / "run.h5", {two_bridge_snapshot()},
                 {{"eps1", {0, 0.01, 0.02}}, {"q", {0, 5e4}}});
  expect_input_error([&] { read_series(dir / "run.h5"); },
                     "dataset /series/q has 2 rows, /series/step has 3");
}

namespace {
// Rewrites the root attribute `status` of a fixture file (a fixed-length string).
void set_status(const std::filesystem::path& file, const std::string& status) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  if (H5Aexists(f, "status") > 0) {
    EXPECT_GE(H5Adelete(f, "status"), 0);
  }
  if (!status.empty()) {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, status.size());
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(f, "status", type, space, H5P_DEFAULT, H5P_DEFAULT);
    EXPECT_GE(H5Awrite(a, type, status.data()), 0);
    H5Aclose(a), H5Sclose(space), H5Tclose(type);
  }
  H5Fclose(f);
}
} // namespace

// A completed run holds finite values only (the solver stops at the first non-finite
// state), so a NaN in one is a damaged file; a failed run may end in one, and is drawn.
TEST(RunfileReader, NonFiniteValueRefusedInACompletedRunOnly) {
  const auto dir = fresh_directory("reader-nan");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  write_run_file(dir / "run.h5", {two_bridge_snapshot()},
                 {{"eps1", {0, 0.01, 0.02}}, {"q", {0, 5e4, nan}}});
  expect_input_error([&] { read_series(dir / "run.h5"); },
                     "dataset /series/q row 2: nan is not finite (a completed run holds only "
                     "finite values)");
  set_status(dir / "run.h5", "failed");
  EXPECT_TRUE(std::isnan(read_series(dir / "run.h5").column("q")[2]));
}

// The root attribute status is required, and one of the four the solver writes.
TEST(RunfileReader, MissingOrUnknownStatusIsRefused) {
  const auto dir = fresh_directory("reader-status");
  write_run_file(dir / "run.h5", {two_bridge_snapshot()}, {{"q", {0, 5e4}}});
  set_status(dir / "run.h5", "");
  expect_input_error([&] { read_series(dir / "run.h5"); }, "attribute /@status is missing");
  expect_input_error([&] { read_snapshot(dir / "run.h5", "drying"); },
                     "attribute /@status is missing");
  set_status(dir / "run.h5", "done");
  expect_input_error([&] { read_series(dir / "run.h5"); },
                     "attribute /@status is 'done'; expected running, completed, step_limit or "
                     "failed");
}

TEST(RunfileReader, NotAFileOrNotHdf5) {
  const auto dir = fresh_directory("reader-nofile");
  expect_input_error([&] { read_series(dir / "absent.h5"); }, "no such file");
  { std::ofstream(dir / "text.h5") << "hello"; }
  expect_input_error([&] { read_series(dir / "text.h5"); }, "not an HDF5 file");
}
