// `pendular-solve bridge`: outputs, exit codes and messages, through the library entry point
// and as a process (the test driver wires add_bridge_command like pendular-solve does).
#include <gtest/gtest.h>

#include <unistd.h> // getpid: temporary names unique per process

#include <CLI/CLI.hpp>

#include <array>
#include <cstdio>
#include <sstream>
#include <string>

#include "bridge/bridge_command.hpp"
#include "bridge/exact_solver.hpp"
#include "bridge/table.hpp"
#include "bridge/table_h5.hpp"

#include <filesystem>
#include <fstream>

namespace pendular::bridge {
namespace {

struct CliResult {
  int code;
  std::string out, err;
};

CliResult run(std::vector<std::string> args) {
  CLI::App app;
  int code = -1;
  add_bridge_command(app, code);
  args.insert(args.begin(), "bridge");
  std::vector<const char*> argv{"pendular-solve"};
  for (auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  auto* ob = std::cout.rdbuf(out.rdbuf());
  auto* eb = std::cerr.rdbuf(err.rdbuf());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    code = 100;
  }
  std::cout.rdbuf(ob);
  std::cerr.rdbuf(eb);
  return {code, out.str(), err.str()};
}

double field(const std::string& json, const std::string& key) {
  const auto p = json.find("\"" + key + "\": ");
  if (p == std::string::npos) return std::nan("");
  return std::stod(json.substr(p + key.size() + 4));
}

TEST(Command, SeparationQueryPrintsTheExactBridge) {
  const CliResult r = run({"--radius-ratio", "1.5", "--suction-star", "100", "--contact-angle-deg",
                           "10", "--separation-star", "0.005", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const Bridge b = ExactSolver({1.5, 100.0, 10.0 * deg}).at_separation(0.005);
  EXPECT_NEAR(field(r.out, "force_star"), b.force, 1e-10 * b.force);
  EXPECT_NEAR(field(r.out, "volume_star"), b.volume, 1e-10 * b.volume);
  EXPECT_NEAR(field(r.out, "delta1_deg"), b.delta1 / deg, 1e-9);
  for (const char* k :
       {"exists", "force_star", "volume_star", "separation_star", "delta1_deg", "delta2_deg",
        "neck_radius_star", "rupture_separation_star", "suction_star", "model"})
    EXPECT_NE(r.out.find(std::string("\"") + k + "\""), std::string::npos) << k;
}

// --profile-csv: the meridian, from the small sphere's contact line (y = R1 sin δ1) to the
// large one's (y = sin δ2), as CSV with a header.
TEST(Command, ProfileCsvRunsBetweenTheContactLines) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("pendular_profile_" + std::to_string(::getpid()) + ".csv"))
                               .string();
  const CliResult r = run({"--radius-ratio", "2", "--suction-star", "50", "--separation-star",
                           "0.01", "--profile-csv", path, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream f(path);
  std::string header, line, last;
  std::getline(f, header);
  EXPECT_EQ(header, "s_star,x_star,y_star,psi_rad");
  std::getline(f, line);
  std::vector<double> first, end;
  auto parse = [](const std::string& l) {
    std::vector<double> v;
    std::stringstream ss(l);
    std::string x;
    while (std::getline(ss, x, ',')) v.push_back(std::stod(x));
    return v;
  };
  first = parse(line);
  int n = 1;
  while (std::getline(f, line)) {
    last = line;
    ++n;
  }
  end = parse(last);
  EXPECT_GT(n, 10);
  const double d1 = field(r.out, "delta1_deg") * deg, d2 = field(r.out, "delta2_deg") * deg;
  EXPECT_NEAR(first[2], 0.5 * std::sin(d1), 1e-12);
  EXPECT_NEAR(end[2], std::sin(d2), 1e-9);
  std::filesystem::remove(path);
}

// Overlap (S* < 0) is answered with the bridge at contact, reported at S* = 0, by each kind of
// model (solver, table, closed form).
TEST(Command, OverlapAnswersTheContactBridge) {
  for (const char* m : {"exact", "table", "willett-numeric"}) {
    const CliResult a = run({"--radius-ratio", "1.5", "--suction-star", "200", "--separation-star",
                             "-0.01", "--model", m, "--json"});
    const CliResult b = run({"--radius-ratio", "1.5", "--suction-star", "200", "--separation-star",
                             "0", "--model", m, "--json"});
    ASSERT_EQ(a.code, 0) << m << a.err;
    EXPECT_EQ(field(a.out, "force_star"), field(b.out, "force_star")) << m;
    // the exact model reports its computed S*, zero to root accuracy (1e-12·S*_rup)
    EXPECT_NEAR(field(a.out, "separation_star"), 0.0,
                1e-12 * field(a.out, "rupture_separation_star"))
        << m;
  }
}

TEST(Command, BeyondRuptureIsExistsFalseWithExitZero) {
  const CliResult r =
      run({"--radius-ratio", "1", "--suction-star", "100", "--separation-star", "0.5", "--json"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("\"exists\": false"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"force_star\": null"), std::string::npos);
}

TEST(Command, EveryModelAnswers) {
  for (const char* m :
       {"exact", "table", "toroidal", "willett-numeric", "willett-analytic", "rabinovich"}) {
    const CliResult r = run({"--radius-ratio", "2", "--suction-star", "300", "--separation-star",
                             "0.001", "--model", m, "--json"});
    ASSERT_EQ(r.code, 0) << m << ": " << r.err;
    EXPECT_NE(r.out.find("\"exists\": true"), std::string::npos) << m << ": " << r.out;
    EXPECT_GT(field(r.out, "force_star"), 0.0) << m;
    const CliResult rr =
        run({"--radius-ratio", "2", "--suction-star", "300", "--rupture", "--model", m, "--json"});
    EXPECT_EQ(rr.code, 0) << m << ": " << rr.err;
    EXPECT_GT(field(rr.out, "rupture_separation_star"), 0.0) << m;
  }
}

// --model table --table-file: the stored table answers, exactly as the library would.
TEST(Command, TableModelReadsAStoredTable) {
  TableSpec sp;
  sp.r_max = 3.0;
  sp.n_r = 6;
  sp.u_min = 50.0;
  sp.u_max = 500.0;
  sp.n_u = 6;
  sp.n_xi = 17;
  const BridgeTable t = BridgeTable::build(sp);
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("pendular_cli_table_" + std::to_string(::getpid()) + ".h5"))
                               .string();
  save_table(t, path);
  const CliResult r = run({"--radius-ratio", "2.2", "--suction-star", "120", "--separation-star",
                           "0.003", "--model", "table", "--table-file", path, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const TableBridge b = t.at(2.2, 120.0, 0.003);
  ASSERT_TRUE(b.exists);
  EXPECT_NEAR(field(r.out, "force_star"), b.force, 1e-11 * b.force); // 12 digits printed
  const CliResult out = run({"--radius-ratio", "4", "--suction-star", "120", "--separation-star",
                             "0.003", "--model", "table", "--table-file", path});
  EXPECT_EQ(out.code, 2); // outside the stored table's range: refused, not extrapolated
  EXPECT_NE(out.err.find("outside the table"), std::string::npos) << out.err;
  std::filesystem::remove(path);
}

// The question of the issue: at θ = 89.9° (r = 1.5, u* = 14) the exact solver has no bridge;
// the table model must not answer one. It refuses the angle (exit 2, the option, the value
// and the table's range named; nothing on stdout) where it used to print F* = V* = 1 with
// status ok. Around the exact solver's switch (between 89.8° and 89.85° here) the table
// refuses both sides: its range ends at 89°, where it answers the exact bridge (F* to 1e-5
// relative, the default resolution's accuracy; 12 digits printed).
TEST(Command, TableModelRefusesContactAnglesBeyondItsRange) {
  auto query = [](const std::string& model, const std::string& theta) {
    return run({"--radius-ratio", "1.5", "--suction-star", "14", "--contact-angle-deg", theta,
                "--separation-star", "0", "--model", model, "--json"});
  };
  const CliResult exact = query("exact", "89.9");
  ASSERT_EQ(exact.code, 0) << exact.err;
  EXPECT_NE(exact.out.find("\"status\": \"no_solution\""), std::string::npos) << exact.out;
  EXPECT_NE(query("exact", "89.8").out.find("\"status\": \"ok\""), std::string::npos);
  EXPECT_NE(query("exact", "89.85").out.find("\"status\": \"no_solution\""), std::string::npos);
  for (const char* theta : {"89.9", "89.85", "89.8", "89.01"}) {
    const CliResult t = query("table", theta);
    EXPECT_EQ(t.code, 2) << theta << ": " << t.out;
    EXPECT_TRUE(t.out.empty()) << theta << ": " << t.out;
    EXPECT_NE(t.err.find(std::string("--contact-angle-deg ") + theta +
                         " outside the table's "
                         "range [0, 89]"),
              std::string::npos)
        << t.err;
  }
  const CliResult edge = query("table", "89");
  ASSERT_EQ(edge.code, 0) << edge.err;
  const Bridge b = ExactSolver({1.5, 14.0, 89.0 * deg}).at_contact();
  ASSERT_TRUE(b.exists);
  EXPECT_NEAR(field(edge.out, "force_star"), b.force, 1e-5 * b.force);
  EXPECT_NEAR(field(edge.out, "volume_star"), b.volume, 1e-5 * b.volume);
}

// A stored table covers one contact angle: asked at another, it refuses instead of
// answering with its own angle's bridge.
TEST(Command, StoredTableRefusesAnotherContactAngle) {
  TableSpec sp;
  sp.contact_angle = 20.0 * deg;
  sp.n_r = 4;
  sp.n_xi = 9;
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("pendular_cli_theta_" + std::to_string(::getpid()) + ".h5"))
                               .string();
  save_table(BridgeTable::build(sp), path);
  auto query = [&](const char* theta) {
    return run({"--radius-ratio", "1.5", "--suction-star", "1", "--contact-angle-deg", theta,
                "--separation-star", "0.01", "--model", "table", "--table-file", path});
  };
  EXPECT_EQ(query("20").code, 0);
  const CliResult r = query("30");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--contact-angle-deg 30 is not the stored table's 20"), std::string::npos)
      << r.err;
  std::filesystem::remove(path);
}

TEST(Command, VolumeModeFindsTheSuction) {
  const Bridge b = ExactSolver({1.0, 250.0, 0.0}).at_separation(0.002);
  char v[64];
  std::snprintf(v, sizeof v, "%.17g", b.volume);
  const CliResult r =
      run({"--radius-ratio", "1", "--volume-star", v, "--separation-star", "0.002", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  // the inverse converges to 1e-13; the JSON prints 12 significant digits
  EXPECT_NEAR(field(r.out, "suction_star"), 250.0, 1e-9 * 250.0);
}

TEST(Command, InvalidInputExitsTwoNamingOptionAndRange) {
  struct Bad {
    std::vector<std::string> args;
    std::string option, range;
  };
  const std::vector<Bad> bad = {
      {{"--radius-ratio", "0.9", "--suction-star", "1", "--rupture"},
       "--radius-ratio",
       "[1, 1000]"},
      {{"--radius-ratio", "1", "--suction-star", "-2", "--rupture"}, "--suction-star", "[0, 1e6]"},
      {{"--radius-ratio", "1", "--suction-star", "1", "--contact-angle-deg", "90", "--rupture"},
       "--contact-angle-deg",
       "[0, 90)"},
      {{"--radius-ratio", "1", "--volume-star", "-1", "--separation-star", "0"},
       "--volume-star",
       "(0, inf)"},
      {{"--radius-ratio", "1", "--suction-star", "1"}, "exactly one of", ""},
      {{"--radius-ratio", "1", "--suction-star", "1", "--rupture", "--model", "magic"},
       "--model",
       "exact"},
  };
  for (const Bad& b : bad) {
    const CliResult r = run(b.args);
    EXPECT_EQ(r.code, 2) << b.option;
    EXPECT_NE(r.err.find(b.option), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(b.range), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

// As a process: exit status and stdout of the real executable path.
TEST(Command, DriverProcessExitCodes) {
  auto sh = [](const std::string& args) {
    const std::string cmd =
        std::string(PENDULAR_BRIDGE_CLI_DRIVER) + " bridge " + args + " 2>/dev/null";
    std::FILE* p = popen(cmd.c_str(), "r");
    std::string out;
    std::array<char, 512> buf;
    while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
    const int status = pclose(p);
    return std::make_pair(WEXITSTATUS(status), out);
  };
  auto [c0, o0] = sh("--radius-ratio 1 --suction-star 10 --rupture --json");
  EXPECT_EQ(c0, 0);
  EXPECT_NE(o0.find("\"exists\": true"), std::string::npos);
  auto [c1, o1] = sh("--radius-ratio 1 --suction-star 10 --separation-star 3 --json");
  EXPECT_EQ(c1, 0);
  EXPECT_NE(o1.find("\"exists\": false"), std::string::npos);
  auto [c2, o2] = sh("--radius-ratio 0.2 --suction-star 10 --rupture");
  EXPECT_EQ(c2, 2);
}

} // namespace
} // namespace pendular::bridge
