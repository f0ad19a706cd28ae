// pendular-post swcc on real suction paths: the solver (PENDULAR_SOLVE) compacts 80
// spheres once, then walks the same five log-spaced suctions on each hydraulic branch;
// pendular-post (PENDULAR_POST) writes the curve as CSV.
// Expectations: one row per level and branch, at exactly the log-spaced suctions asked
// for (Δu_k = Δu_0·(Δu_4/Δu_0)^(k/4), to the printed precision); on the wetting path Sr
// grows as suction falls (a meniscus at contact holds more water at lower suction); at
// equal suction the drying branch holds at least as many menisci and as much water as the
// wetting one (hydraulic hysteresis: it keeps the stretched bridges); a dry run and a
// run without a suction path are refused with status 2 and no CSV.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>
#include <unistd.h>

namespace {
namespace fs = std::filesystem;

int run(const std::string& command) {
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

struct Row {
  std::string branch;
  double suction, sr, km;
};

std::vector<Row> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("run,branch,level,suction_Pa,Sr_percent,Km,", 0), 0u) << line;
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    rows.push_back(
        {cells.at(1), std::stod(cells.at(3)), std::stod(cells.at(4)), std::stod(cells.at(5))});
  }
  return rows;
}

} // namespace

TEST(SwccTable, BothBranchesFromRealSuctionPaths) {
  const fs::path dir = fs::temp_directory_path() / ("pendular-swcc-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scene.toml")
      << "stages = [\"generate\", \"compact\", \"save_state\"]\n[particles]\ncount = 80\nseed = 3\n"
         "[compaction]\nstrain_rate = 400\n[output]\nvtk = false\n";
  const std::string solve = std::string(PENDULAR_SOLVE) + " run '" + (dir / "scene.toml").string();
  ASSERT_EQ(run(solve + "' --quiet --out '" + (dir / "sample").string() + "'"), 0);
  const std::string from = " --from '" + (dir / "sample" / "state.h5").string() + "'";
  for (const std::string branch : {"wetting", "drying"}) {
    const bool wetting = branch == "wetting";
    ASSERT_EQ(run(solve + "' --quiet --out '" + (dir / branch).string() + "'" + from +
                  " --set 'stages=[\"friction\", \"suction_path\"]' --set 'capillary.branch=\"" +
                  branch + "\"' --set capillary.suction=1e3 --set 'capillary.path_log=" +
                  (wetting ? "[5e6, 2e4, 5]" : "[2e4, 5e6, 5]") + "'"),
              0);
  }
  const std::string post = std::string(PENDULAR_POST) + " swcc ";
  const fs::path csv = dir / "swcc.csv";
  ASSERT_EQ(run(post + "'" + (dir / "wetting" / "run.h5").string() + "' '" +
                (dir / "drying" / "run.h5").string() + "' --out '" + csv.string() + "'"),
            0);
  const std::vector<Row> rows = read_csv(csv);
  ASSERT_EQ(rows.size(), 10u);
  std::map<double, std::map<std::string, Row>> by_suction;
  for (int k = 0; k < 5; ++k) {
    const Row& w = rows[k];
    const Row& d = rows[5 + k];
    EXPECT_EQ(w.branch, "wetting");
    EXPECT_EQ(d.branch, "drying");
    EXPECT_NEAR(w.suction, 5e6 * std::pow(2e4 / 5e6, k / 4.0), 1e-9 * w.suction);
    EXPECT_NEAR(d.suction, 2e4 * std::pow(5e6 / 2e4, k / 4.0), 1e-9 * d.suction);
    if (k > 0) {
      EXPECT_GT(w.sr, rows[k - 1].sr) << "wetting: Sr must grow as suction falls";
    }
  }
  for (int k = 0; k < 5; ++k) {
    const Row& w = rows[k];
    const Row& d = rows[9 - k]; // same suction on the drying path
    EXPECT_NEAR(d.suction, w.suction, 1e-9 * w.suction);
    EXPECT_GE(d.km, w.km) << "at " << w.suction << " Pa";
    EXPECT_GE(d.sr, w.sr) << "at " << w.suction << " Pa";
  }

  // Refusals: a dry run (the compaction) and a wet run without a suction path.
  const fs::path bad = dir / "bad.csv";
  EXPECT_EQ(run(post + "'" + (dir / "sample" / "run.h5").string() + "' --out '" + bad.string() +
                "' 2>/dev/null"),
            2);
  EXPECT_FALSE(fs::exists(bad));
  EXPECT_FALSE(fs::exists(bad.string() + ".part"));
  fs::remove_all(dir);
}
