// pendular-render: headless PNG figures (bridge networks, curves, tables, Mohr circles).
//
// Exit status: 0 success; 2 bad input (options, missing file/dataset/column, empty table,
// unknown format version), with a message naming the culprit and no PNG written; 1 the
// rendering itself failed.
#include "app/build_info.hpp"
#include "commands.hpp"

#include "errors.hpp"

#include <iostream>

namespace {
int render_main(int argc, char** argv) {
  using namespace pendular::render;
  CLI::App app{"pendular-render: figures of pendular runs without a display (OSMesa)"};
  app.set_version_flag("--version", pendular::version_line("pendular-render"),
                       "print the code version, build type and instruction set, and exit");
  app.require_subcommand(1);
  cli::Action action;
  cli::add_network_command(app, action);
  cli::add_curves_command(app, action);
  cli::add_table_command(app, action);
  cli::add_mohr_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    action();
  } catch (const InputError& e) {
    std::cerr << "pendular-render: error: " << e.what() << "\n";
    return 2;
  } catch (const RenderError& e) {
    std::cerr << "pendular-render: rendering failed: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "pendular-render: unexpected error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
} // namespace

// Nothing escapes main: an error no command caught is one line and exit 1, never an abort.
int main(int argc, char** argv) {
  try {
    return render_main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "pendular-render: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "pendular-render: unexpected error (not a standard exception)\n";
  }
  return 1;
}
