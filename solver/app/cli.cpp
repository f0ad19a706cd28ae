// pendular-solve: the solver's command line. Subcommands: run (a scene), scene (the
// effective scene after overrides), keys (the scene key reference, plain or --markdown),
// bridge (single liquid-bridge questions, when built with the bridge library); --version.
#include "app/cli.hpp"
#include "app/build_info.hpp"
#include "app/run_command.hpp"
#include "io/scene.hpp"
#include "runfile/h5file.hpp"
#include <CLI/CLI.hpp>
#include <iostream>
#ifdef PENDULAR_HAVE_BRIDGE_COMMAND
#include "bridge/bridge_command.hpp"
#endif

namespace pendular::app {

namespace {
int parse_and_run(int argc, char** argv) {
  CLI::App app{"pendular-solve: DEM of wet granular media in the pendular regime"};
  app.set_version_flag("--version", version_line("pendular-solve"),
                       "print the code version, build type and instruction set, and exit");
  app.require_subcommand(1);
  int exit_code = 0;

  RunOptions run;
  CLI::App* run_cmd = app.add_subcommand(
      "run", "run a scene: writes DIR/run.h5, DIR/vtk/, DIR/run.pvd, DIR/run.log");
  run_cmd->add_option("scene", run.scene_path, "scene file (TOML)")->required();
  run_cmd->add_option("--out", run.out_dir, "output directory")->required();
  run_cmd->add_option("--threads", run.threads,
                      "OpenMP threads (results are identical for any count)");
  run_cmd->add_option("--set", run.overrides,
                      "override a scene key: section.key=value (repeatable)");
  run_cmd->add_option("--from", run.from_state,
                      "start from a state file written by a save_state stage");
  run_cmd->add_flag("--quiet,-q", run.quiet, "no progress line");
  run_cmd->callback([&] { exit_code = run_scene(run); });

  // The effective scene (every key explicit, overrides applied, validated): campaigns
  // write it beside each run, so a run directory holds exactly what it ran.
  std::string effective_path;
  std::vector<std::string> effective_overrides;
  CLI::App* scene_cmd = app.add_subcommand(
      "scene", "validate a scene with overrides and print it with every key explicit");
  scene_cmd->add_option("scene", effective_path, "scene file (TOML)")->required();
  scene_cmd->add_option("--set", effective_overrides,
                        "override a scene key: section.key=value (repeatable)");
  scene_cmd->callback([&] {
    try {
      std::cout << io::load_scene(effective_path, effective_overrides).text;
    } catch (const io::SceneError& e) {
      std::cerr << "pendular-solve: " << e.what() << "\n";
      exit_code = 2;
    }
  });

  bool markdown = false;
  CLI::App* keys_cmd =
      app.add_subcommand("keys", "print the scene key reference (plain text, one block per key)");
  keys_cmd->add_flag("--markdown", markdown, "as a Markdown table (docs/scenes.md)");
  keys_cmd->callback(
      [&] { std::cout << (markdown ? io::scene_keys_markdown() : io::scene_keys_text()); });

#ifdef PENDULAR_HAVE_BRIDGE_COMMAND
  bridge::add_bridge_command(app, exit_code);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return exit_code;
}
} // namespace

int solve_main(int argc, char** argv) {
  h5::skip_library_shutdown(); // see there: a full disk must not crash the exit
  // Nothing escapes: an error no command caught is still one line and exit 1, never an
  // abort (exit 134).
  try {
    return parse_and_run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "pendular-solve: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "pendular-solve: unexpected error (not a standard exception)\n";
  }
  return 1;
}

} // namespace pendular::app
