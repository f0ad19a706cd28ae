// pendular-render as users run it: bad input -> exit 2, a message naming the culprit, no
// PNG and no .part left; good input -> exit 0 and a PNG of the requested size.
#include "png_probe.hpp"
#include "runfile_fixture.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

using namespace pendular::render::test;

namespace {

struct Outcome {
  int status = -1;
  std::string stderr_text;
};

// Runs the executable with DISPLAY unset, capturing stderr.
Outcome run_cli(const std::string& args, const std::filesystem::path& dir) {
  unsetenv("DISPLAY");
  const auto err = dir / "stderr.txt";
  const std::string cmd =
      std::string(PENDULAR_RENDER_EXE) + " " + args + " 2> " + err.string() + " > /dev/null";
  const int raw = std::system(cmd.c_str());
  Outcome o;
  o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  o.stderr_text = ss.str();
  return o;
}

void expect_refused(const Outcome& o, const std::string& needle, const std::filesystem::path& png) {
  EXPECT_EQ(o.status, 2) << o.stderr_text;
  EXPECT_NE(o.stderr_text.find(needle), std::string::npos) << o.stderr_text;
  EXPECT_FALSE(std::filesystem::exists(png));
  EXPECT_FALSE(std::filesystem::exists(png.string() + ".part"));
}

} // namespace

TEST(Cli, NetworkWritesPngOfRequestedSize) {
  const auto dir = fresh_directory("cli-network");
  write_run_file(dir / "run.h5", {two_bridge_snapshot()});
  const auto png = dir / "net.png";
  const auto o =
      run_cli("network " + (dir / "run.h5").string() +
                  " --last --camera front --width 320 --height 200 --out " + png.string(),
              dir);
  ASSERT_EQ(o.status, 0) << o.stderr_text;
  const Picture p = read_png(png);
  EXPECT_EQ(p.width, 320);
  EXPECT_EQ(p.height, 200);
  EXPECT_FALSE(std::filesystem::exists(png.string() + ".part"));
}

TEST(Cli, MissingDatasetIsNamedAndNoPng) {
  const auto dir = fresh_directory("cli-missing");
  auto s = two_bridge_snapshot();
  s.omit = {"radius"};
  write_run_file(dir / "run.h5", {s});
  const auto png = dir / "net.png";
  expect_refused(run_cli("network " + (dir / "run.h5").string() + " --out " + png.string(), dir),
                 "/snapshots/drying/radius is missing", png);
}

TEST(Cli, UnknownFormatVersionIsRefused) {
  const auto dir = fresh_directory("cli-version");
  write_run_file(dir / "run.h5", {two_bridge_snapshot()}, {}, 7);
  const auto png = dir / "net.png";
  expect_refused(run_cli("network " + (dir / "run.h5").string() + " --out " + png.string(), dir),
                 "format_version 7 is not supported", png);
}

TEST(Cli, EmptyTableIsRefused) {
  const auto dir = fresh_directory("cli-empty");
  std::ofstream(dir / "swcc.csv") << "suction_Pa,Sr_percent\n";
  const auto png = dir / "swcc.png";
  expect_refused(run_cli("table " + (dir / "swcc.csv").string() +
                             " --x suction_Pa --y Sr_percent --out " + png.string(),
                         dir),
                 "empty", png);
}

TEST(Cli, UnknownColumnIsNamed) {
  const auto dir = fresh_directory("cli-column");
  std::ofstream(dir / "c.csv") << "Sr_percent,c_Pa\n5,1000\n10,1500\n";
  const auto png = dir / "c.png";
  expect_refused(run_cli("table " + (dir / "c.csv").string() +
                             " --x Sr_percent --y cohesion_Pa --out " + png.string(),
                         dir),
                 "'cohesion_Pa' does not exist", png);
}

TEST(Cli, UnknownSeriesColumnIsNamed) {
  const auto dir = fresh_directory("cli-series");
  write_run_file(dir / "run.h5", {two_bridge_snapshot()}, {{"eps1", {0, 0.01}}, {"q", {0, 1e4}}});
  const auto png = dir / "q.png";
  expect_refused(
      run_cli("curves " + (dir / "run.h5").string() + " --x eps1 --y suction --out " + png.string(),
              dir),
      "'suction' does not exist", png);
}

TEST(Cli, BadOptionValueIsRefused) {
  const auto dir = fresh_directory("cli-option");
  write_run_file(dir / "run.h5", {two_bridge_snapshot()});
  const auto png = dir / "net.png";
  expect_refused(
      run_cli("network " + (dir / "run.h5").string() + " --camera diagonal --out " + png.string(),
              dir),
      "camera preset 'diagonal'", png);
  expect_refused(run_cli("network " + (dir / "run.h5").string() + " --particle-opacity 1.5 --out " +
                             png.string(),
                         dir),
                 "opacity", png);
}

TEST(Cli, CurvesAcrossTwoRuns) {
  const auto dir = fresh_directory("cli-curves");
  std::filesystem::create_directories(dir / "a");
  std::filesystem::create_directories(dir / "b");
  write_run_file(dir / "a/run.h5", {two_bridge_snapshot()},
                 {{"eps1", {0, 0.01, 0.02}}, {"q", {0, 4e4, 5e4}}});
  write_run_file(dir / "b/run.h5", {two_bridge_snapshot()},
                 {{"eps1", {0, 0.01, 0.02}}, {"q", {0, 6e4, 7e4}}});
  const auto png = dir / "q.png";
  const auto o =
      run_cli("curves " + (dir / "a/run.h5").string() + " " + (dir / "b/run.h5").string() +
                  " --x eps1 --y q --width 400 --height 300 --out " + png.string(),
              dir);
  ASSERT_EQ(o.status, 0) << o.stderr_text;
  const Picture p = read_png(png);
  EXPECT_EQ(p.width, 400);
  EXPECT_EQ(p.height, 300);
}

// --stage takes a stage name as /stages names it: `triaxial` draws (exit 0, a PNG); a name
// the run lacks is refused (exit 2) naming the run, the name and the stages the run has.
TEST(Cli, CurvesStageByName) {
  const auto dir = fresh_directory("cli-curves-stage");
  const auto run = dir / "run.h5";
  write_run_file(
      run, {two_bridge_snapshot()},
      {{"stage", {0, 0, 1, 1, 1}}, {"eps1", {0, 0.19, 0, 0.01, 0.02}}, {"q", {0, 0, 0, 4e4, 5e4}}},
      1, {{0, "compact"}, {1, "triaxial"}});
  const auto png = dir / "q.png";
  const auto o =
      run_cli("curves " + run.string() +
                  " --x eps1 --y q --stage triaxial --width 400 --height 300 --out " + png.string(),
              dir);
  ASSERT_EQ(o.status, 0) << o.stderr_text;
  EXPECT_EQ(read_png(png).width, 400);
  const auto bad = dir / "bad.png";
  const auto refused =
      run_cli("curves " + run.string() + " --y q --stage oedometric --out " + bad.string(), dir);
  expect_refused(refused, run.string() + ": --stage 'oedometric'", bad);
  EXPECT_NE(refused.stderr_text.find("00_compact, 01_triaxial"), std::string::npos)
      << refused.stderr_text;
}
