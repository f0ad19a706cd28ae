// Scene validation: every invalid input is refused before work, naming key, value and
// the allowed range.
#include "io/scene.hpp"
#include <gtest/gtest.h>

using namespace pendular::io;

namespace {
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_scene(text, "test.toml", overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}
} // namespace

TEST(Scene, DefaultsAreThePapersParameters) {
  const Scene s = parse_scene("", "empty");
  EXPECT_EQ(s.particles.radius_min, 1.75e-5); // diameters 0.035–0.07 mm
  EXPECT_EQ(s.particles.radius_max, 3.5e-5);
  EXPECT_EQ(s.material.young_modulus, 50e6);
  EXPECT_EQ(s.material.stiffness_ratio, 0.5);
  EXPECT_EQ(s.material.friction_deg, 30);
  EXPECT_EQ(s.material.compaction_friction_deg, 1);
  EXPECT_EQ(s.particles.density, 2600);
  EXPECT_EQ(s.engine.damping, 0.2);
  EXPECT_EQ(s.compaction.stress, s.loading.confinement); // follows confinement by default
}

TEST(Scene, ParsesSectionsListsAndOverrides) {
  const Scene s = parse_scene("stages = [\"generate\", \"compact\"]\n[particles]\ncount = 500\n"
                              "[loading]\nconfinement = 5e3\n",
                              "t", {"particles.seed=9", "engine.gravity=[0, 0, -9.81]"});
  EXPECT_EQ(s.stages, (std::vector<std::string>{"generate", "compact"}));
  EXPECT_EQ(s.particles.count, 500);
  EXPECT_EQ(s.particles.seed, 9);
  EXPECT_EQ(s.loading.confinement, 5e3);
  EXPECT_EQ(s.compaction.stress, 5e3);
  EXPECT_EQ(s.engine.gravity.z(), -9.81);
  // The effective scene round-trips to the same values.
  const Scene again = parse_scene(s.text, "effective");
  EXPECT_EQ(again.text.substr(again.text.find('\n')), s.text.substr(s.text.find('\n')));
}

TEST(Scene, RefusesUnknownKeyNamingIt) {
  const auto e = error_of("[particles]\ncuont = 5\n");
  EXPECT_NE(e.find("particles.cuont"), std::string::npos) << e;
  EXPECT_NE(e.find("allowed keys"), std::string::npos) << e;
}

TEST(Scene, RefusesOutOfRangeWithKeyValueAndRange) {
  const auto e = error_of("[particles]\ncount = -5\n");
  EXPECT_NE(e.find("particles.count"), std::string::npos) << e;
  EXPECT_NE(e.find("-5"), std::string::npos) << e;
  EXPECT_NE(e.find("[1, 10000000]"), std::string::npos) << e;
  EXPECT_NE(error_of("[material]\nfriction_deg = 90\n").find("[0, 90)"), std::string::npos);
}

TEST(Scene, RefusesWrongTypesAndNonFiniteNumbers) {
  EXPECT_NE(error_of("[particles]\ncount = 1.5\n").find("particles.count"), std::string::npos);
  EXPECT_NE(error_of("[particles]\nradius_min = abc\n").find("particles.radius_min"),
            std::string::npos);
  EXPECT_NE(error_of("[particles]\nradius_min = nan\n").find("'nan'"), std::string::npos);
  EXPECT_NE(error_of("[loading]\nconfinement = inf\n").find("loading.confinement"),
            std::string::npos);
  EXPECT_NE(error_of("[output]\nvtk = 3\n").find("output.vtk"), std::string::npos);
  EXPECT_NE(error_of("stages = [\"generate\", \"dance\"]\n").find("dance"), std::string::npos);
}

TEST(Scene, RefusesDuplicatesAndInconsistentRadii) {
  EXPECT_NE(error_of("[particles]\ncount = 5\n[particles]\nseed = 2\n").find("appears twice"),
            std::string::npos);
  EXPECT_NE(error_of("[particles]\ncount = 5\ncount = 6\n").find("given twice"),
            std::string::npos); // CLI11 merges repeats
  const auto e = error_of("[particles]\nradius_min = 2e-5\nradius_max = 1e-5\n");
  EXPECT_NE(e.find("particles.radius_max"), std::string::npos) << e;
  EXPECT_NE(error_of("", {"particles.count"}).find("section.key=value"), std::string::npos);
  EXPECT_NE(error_of("", {"nosuch.key=1"}).find("nosuch.key"), std::string::npos);
}

// output.state_file is a name inside --out: the run joins it to the output folder, so a
// separator, '..', an absolute path or a name of the run's own files would write outside the
// folder or over the run's results.
TEST(Scene, StateFileIsANameInsideTheOutputFolder) {
  for (const std::string bad : {"../victim.txt", "/tmp/victim.h5", "sub/state.h5", "..", ".",
                                "run.h5", "run.h5.part", "run.failed.h5", "run.pvd", "run.log",
                                ".run.lock", "vtk", "state.h5.part", "run.anything"}) {
    const auto e = error_of("", {"output.state_file=" + bad});
    EXPECT_NE(e.find("output.state_file"), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find("'" + bad + "'"), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find("a file name inside --out"), std::string::npos) << bad << ": " << e;
  }
  // The same rule for the scene file's value, and for an empty or over-long name.
  EXPECT_NE(error_of("[output]\nstate_file = \"../x.h5\"\n").find("output.state_file"),
            std::string::npos);
  EXPECT_NE(error_of("[output]\nstate_file = \"\"\n").find("output.state_file"), std::string::npos);
  EXPECT_NE(error_of("", {"output.state_file=" + std::string(256, 'a')}).find("255"),
            std::string::npos);
  // Names are accepted as they are (campaigns name samples freely).
  EXPECT_EQ(parse_scene("", "t", {"output.state_file=sample-N500 seed 2.h5"}).output.state_file,
            "sample-N500 seed 2.h5");
  EXPECT_EQ(parse_scene("[output]\nstate_file = \"..state.h5\"\n", "t").output.state_file,
            "..state.h5");
}

// Messages quote what the user wrote; control characters and NULs are shown escaped so the
// message is one printable line (a NUL would otherwise end what() early).
TEST(Scene, MessagesShowControlCharactersEscaped) {
  const std::string nul_text = std::string("[particles]\ncount = 5") + '\0' + "x\n";
  const auto e = error_of(nul_text);
  EXPECT_NE(e.find("particles.count"), std::string::npos) << e;
  EXPECT_NE(e.find("5\\x00x"), std::string::npos) << e;
  const auto esc = error_of("[particles]\ncount = 1\x1b[2J\n");
  EXPECT_NE(esc.find("1\\x1b[2J"), std::string::npos) << esc;
  EXPECT_EQ(esc.find('\x1b'), std::string::npos) << esc;
  const auto nl = error_of("[capillary]\nbranch = \"wet\\nting\"\n");
  EXPECT_NE(nl.find("wet\\nting"), std::string::npos) << nl;
  EXPECT_EQ(nl.find('\n'), std::string::npos) << nl;
  const auto set = error_of("", {"capillary.model=ex\tact\r"});
  EXPECT_NE(set.find("ex\\tact"), std::string::npos) << set;
  EXPECT_EQ(printable(std::string("a\0b\x7f\xc3\xa9", 6)), "a\\x00b\\x7f\xc3\xa9"); // UTF-8 kept
}

// A key given more than once through --set: campaigns compose override groups (a base
// group, then a knob that replaces one of its keys), so the last value wins; the effective
// scene records the replacement so that the run file shows it.
TEST(Scene, RepeatedSetLastOneWinsAndIsRecorded) {
  const Scene s = parse_scene("", "t", {"engine.damping=0.1", "engine.damping=0.3"});
  EXPECT_EQ(s.engine.damping, 0.3);
  EXPECT_NE(s.text.find("# --set engine.damping given 2 times: the last (0.3) is used"),
            std::string::npos)
      << s.text;
  EXPECT_EQ(parse_scene("", "t", {"engine.damping=0.1"}).text.find("given"), std::string::npos);
}

// The generation's cube (side (N·E[4/3·π·R³]/φ)^(1/3)) must be wider than the largest
// sphere: one sphere at the default radii (1.75e-5–3.5e-5 m, E[R³] = 2.01e-14 m³) and
// φ = 0.3 gets a side of (4/3·π·2.01e-14 m³/0.3)^(1/3) = 6.55e-5 m < 7e-5 m; two get
// 8.25e-5 m. The largest fraction for one sphere is 8.42e-14 m³/(7e-5 m)³ = 0.2454.
TEST(Scene, RefusesACloudWhoseBoxCannotHoldASphere) {
  const auto e = error_of("", {"particles.count=1"});
  EXPECT_NE(e.find("'particles.count' = '1'"), std::string::npos) << e;
  EXPECT_NE(e.find("'generation.solid_fraction' = '0.3'"), std::string::npos) << e;
  EXPECT_NE(e.find("6.55e-05 m, is not wider than the largest sphere (7e-05 m)"), std::string::npos)
      << e;
  EXPECT_NE(e.find("particles.count ≥ 2"), std::string::npos) << e;
  EXPECT_NE(e.find("generation.solid_fraction < 0.245"), std::string::npos) << e;
  EXPECT_EQ(error_of("", {"particles.count=2"}), "");
  EXPECT_EQ(error_of("", {"particles.count=1", "generation.solid_fraction=0.2"}), "");
  // Only a scene that generates is held to it (a --from run keeps the state's spheres).
  EXPECT_EQ(error_of("", {"particles.count=1", "stages=[\"triaxial\"]"}), "");
}

// Equal spheres jam before φ = 0.3 (measured: every count from 10 and every seed tried
// failed, see kJamming); the default φ = 0.3 with equal radii is refused, 0.29 is allowed,
// and so are fewer than 10 spheres (a seed in twenty places them); a 2:1 range (the
// default) is held to nothing below the key's own limit 0.35.
TEST(Scene, RefusesASolidFractionTheGenerationJamsBelow) {
  const std::vector<std::string> equal = {"particles.radius_min=2e-5", "particles.radius_max=2e-5"};
  const auto e = error_of("", equal);
  EXPECT_NE(e.find("'particles.radius_max' = '2e-05'"), std::string::npos) << e;
  EXPECT_NE(e.find("jams below solid fraction 0.3 "), std::string::npos) << e;
  EXPECT_NE(e.find("allowed: generation.solid_fraction < 0.3,"), std::string::npos) << e;
  auto with = [](std::vector<std::string> v, const std::string& extra) {
    v.push_back(extra);
    return v;
  };
  EXPECT_EQ(error_of("", with(equal, "generation.solid_fraction=0.29")), "");
  EXPECT_EQ(error_of("", with(equal, "particles.count=9")), "");
  EXPECT_NE(error_of("", with(equal, "particles.count=10")), "");
  // A ratio of 1.03 takes the 1.05 row (0.31): refused at 0.31, allowed at 0.3.
  const std::vector<std::string> narrow = {"particles.radius_min=2e-5",
                                           "particles.radius_max=2.06e-5"};
  EXPECT_NE(error_of("", with(narrow, "generation.solid_fraction=0.31"))
                .find("jams below solid fraction 0.31 "),
            std::string::npos);
  EXPECT_EQ(error_of("", narrow), "");
  EXPECT_EQ(error_of("", {"generation.solid_fraction=0.35"}), "");
}
