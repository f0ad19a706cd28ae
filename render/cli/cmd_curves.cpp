// pendular-render curves: run series across runs (q–ε1, εv–ε1, Km–ε1, ...).
#include "commands.hpp"

#include "errors.hpp"
#include "figure_curves.hpp"
#include "headless_window.hpp"
#include "png_output.hpp"

#include <memory>

namespace pendular::render::cli {

namespace {

struct CurvesArgs {
  std::vector<std::filesystem::path> runs;
  std::string x = "eps1";
  std::vector<std::string> ys;
  std::vector<std::string> labels;
  std::string stage; // empty: the last loading stage (stage_choice.hpp)
  std::string title;
  FigureOutput output;
};

void run(const CurvesArgs& a) {
  check_output(a.output);
  if (!a.labels.empty() && a.labels.size() != a.runs.size())
    throw InputError(std::to_string(a.labels.size()) + " --label given for " +
                     std::to_string(a.runs.size()) + " run files");
  std::vector<RunCurve> runs;
  for (std::size_t i = 0; i < a.runs.size(); ++i)
    runs.push_back({a.runs[i], a.labels.empty() ? "" : a.labels[i]});
  ChartSpec spec = curves_chart(runs, a.x, a.ys, a.stage);
  spec.title = a.title;
  HeadlessWindow window(a.output.width, a.output.height);
  write_png_atomically(draw_chart(window, spec), a.output.out);
}

} // namespace

void add_curves_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<CurvesArgs>();
  auto* cmd = app.add_subcommand("curves", "series of one or more runs, e.g. q against eps1");
  cmd->add_option("runs", args->runs, "run files (run.h5)")->required();
  cmd->add_option("--x", args->x, "series column on the x axis")->capture_default_str();
  cmd->add_option("--y", args->ys, "series column(s) on the y axis, comma separated")
      ->required()
      ->delimiter(',')
      ->allow_extra_args(false); // one value per --y: do not swallow the positional files
  cmd->add_option("--label", args->labels, "legend label per run, in order (repeat)")
      ->allow_extra_args(false);
  cmd->add_option("--stage", args->stage,
                  "stage to draw: a name (triaxial), NN_name, an index, or all; default: the "
                  "last triaxial stage, else the last stage with series rows");
  cmd->add_option("--title", args->title, "figure title");
  add_figure_output_options(*cmd, args->output, 1600, 1200);
  cmd->callback([args, &action] { action = [args] { run(*args); }; });
}

} // namespace pendular::render::cli
