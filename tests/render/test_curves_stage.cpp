// Which rows a `curves` figure draws: by default the last loading stage, else the stage a
// name, a group name or an index picks, or every row with "all". Checked on the data the
// chart is given (ChartSpec series, in displayed units: ε1 in %, q in kPa).
#include "errors.hpp"
#include "figure_curves.hpp"
#include "runfile_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace pendular::render;
using namespace pendular::render::test;

namespace {

// A run as the campaigns write it, in three stages: compaction (ε1 0 → 19 %, q = 0: the
// flat line the default must leave out), a wet stage at the compacted state, then the
// triaxial compression, whose strains restart from its own start (0 → 3 %, q up to 52 kPa).
std::filesystem::path three_stage_run(const std::string& name) {
  const auto file = fresh_directory("curves-stage-" + name) / "run.h5";
  write_run_file(file, {two_bridge_snapshot()},
                 {{"stage", {0, 0, 0, 1, 1, 2, 2, 2, 2}},
                  {"eps1", {0, 0.1, 0.19, 0.19, 0.19, 0, 0.01, 0.02, 0.03}},
                  {"q", {0, 0, 0, 0, 0, 0, 4e4, 5e4, 5.2e4}}},
                 1, {{0, "compact"}, {1, "wet"}, {2, "triaxial"}});
  return file;
}

ChartSeries q_curve(const std::filesystem::path& run, const std::string& stage) {
  const ChartSpec spec = curves_chart({{run, ""}}, "eps1", {"q"}, stage);
  EXPECT_EQ(spec.series.size(), 1u);
  return spec.series.at(0);
}

std::pair<double, double> x_range(const ChartSeries& s) {
  const auto [lo, hi] = std::minmax_element(s.x.begin(), s.x.end());
  return {*lo, *hi};
}

template <typename F> void expect_input_error(F f, const std::vector<std::string>& needles) {
  try {
    f();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    for (const auto& needle : needles)
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
          << "'" << needle << "' not in: " << e.what();
  }
}

// 1e-12: the values are 100 × a stored double (ε1 in %), exact to rounding.
constexpr double kTol = 1e-12;

} // namespace

// No --stage: the triaxial stage's four rows only, ε1 from 0 to 3 % (not to the
// compaction's 19 %), q up to 52 kPa. Drawing the whole series gives 9 points and 19 %.
TEST(CurvesStage, DefaultIsTheTriaxialStageOnly) {
  const ChartSeries s = q_curve(three_stage_run("default"), "");
  ASSERT_EQ(s.x.size(), 4u);
  EXPECT_NEAR(x_range(s).first, 0.0, kTol);
  EXPECT_NEAR(x_range(s).second, 3.0, kTol);
  EXPECT_NEAR(*std::max_element(s.y.begin(), s.y.end()), 52.0, kTol);
}

// A run that compresses twice (triaxial, wet, triaxial): the default and the name take the
// last one (stage 2: ε1 to 4 %), the index takes the one asked for (stage 0: ε1 to 1 %).
TEST(CurvesStage, RepeatedNamePicksTheLastStage) {
  const auto file = fresh_directory("curves-stage-repeated") / "run.h5";
  write_run_file(file, {two_bridge_snapshot()},
                 {{"stage", {0, 0, 1, 2, 2, 2}},
                  {"eps1", {0, 0.01, 0.01, 0, 0.02, 0.04}},
                  {"q", {0, 1e4, 1e4, 0, 2e4, 3e4}}},
                 1, {{0, "triaxial"}, {1, "wet"}, {2, "triaxial"}});
  for (const std::string request : {"", "triaxial"}) {
    const ChartSeries s = q_curve(file, request);
    ASSERT_EQ(s.x.size(), 3u) << "--stage '" << request << "'";
    EXPECT_NEAR(x_range(s).second, 4.0, kTol) << "--stage '" << request << "'";
  }
  const ChartSeries first = q_curve(file, "0");
  ASSERT_EQ(first.x.size(), 2u);
  EXPECT_NEAR(x_range(first).second, 1.0, kTol);
}

// Without a triaxial stage (a suction path run: friction, suction_path, save_state), the
// default is the last stage that has series rows: suction_path (stage 1, two rows at
// ε1 = 0.5 %), not save_state (stage 2, a group but no row).
TEST(CurvesStage, WithoutTriaxialTheLastStageWithRows) {
  const auto file = fresh_directory("curves-stage-no-triaxial") / "run.h5";
  write_run_file(file, {two_bridge_snapshot()},
                 {{"stage", {0, 0, 1, 1}}, {"eps1", {0, 0.001, 0.005, 0.005}}, {"q", {0, 0, 0, 0}}},
                 1, {{0, "friction"}, {1, "suction_path"}, {2, "save_state"}});
  const ChartSeries s = q_curve(file, "");
  ASSERT_EQ(s.x.size(), 2u);
  EXPECT_NEAR(x_range(s).first, 0.5, kTol);
  expect_input_error([&] { q_curve(file, "save_state"); },
                     {file.string(), "no row of /series has stage 2 (save_state)"});
}

// A name, its group name and its index pick the same rows (compaction: 3 rows, ε1 to
// 19 %); "all" keeps all 9 rows.
TEST(CurvesStage, NameGroupNameIndexAndAll) {
  const auto file = three_stage_run("names");
  for (const std::string request : {"compact", "00_compact", "0"}) {
    const ChartSeries s = q_curve(file, request);
    ASSERT_EQ(s.x.size(), 3u) << "--stage '" << request << "'";
    EXPECT_NEAR(x_range(s).second, 19.0, kTol) << "--stage '" << request << "'";
  }
  EXPECT_EQ(q_curve(file, "all").x.size(), 9u);
}

// A name the run lacks is refused naming the run, the name and the stages it has.
TEST(CurvesStage, UnknownNameIsRefusedWithTheRunsStages) {
  const auto file = three_stage_run("unknown");
  expect_input_error([&] { q_curve(file, "oedometric"); },
                     {file.string(), "'oedometric'", "00_compact, 01_wet, 02_triaxial"});
  expect_input_error([&] { q_curve(file, "7"); }, {"no row of /series has stage 7"});
}
