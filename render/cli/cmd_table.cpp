// pendular-render table: charts from post-processed CSV tables (SWCC, c–Sr, <Fcap>–Sr, ...).
#include "commands.hpp"

#include "figure_table.hpp"
#include "headless_window.hpp"
#include "png_output.hpp"

#include <memory>

namespace pendular::render::cli {

namespace {

struct TableArgs {
  std::vector<std::filesystem::path> tables;
  TableChartOptions chart;
  std::string group;
  bool points = false, lines = false;
  std::string title, y_label;
  FigureOutput output;
};

void run(TableArgs a) {
  check_output(a.output);
  std::vector<Table> tables;
  for (const auto& f : a.tables) tables.push_back(read_csv(f));
  if (!a.group.empty()) a.chart.group = a.group;
  if (a.points) a.chart.style = ChartSeries::Style::Points;
  if (a.lines) a.chart.style = ChartSeries::Style::Line;
  ChartSpec spec = table_chart(tables, a.chart);
  spec.title = a.title;
  if (!a.y_label.empty()) spec.y_label = a.y_label;
  HeadlessWindow window(a.output.width, a.output.height);
  write_png_atomically(draw_chart(window, spec), a.output.out);
}

} // namespace

void add_table_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<TableArgs>();
  auto* cmd = app.add_subcommand("table", "chart of columns of one or more CSV tables");
  cmd->add_option("tables", args->tables, "CSV tables (header row with unit-carrying names)")
      ->required();
  cmd->add_option("--x", args->chart.x, "column on the x axis")->required();
  cmd->add_option("--y", args->chart.ys, "column(s) on the y axis, comma separated")
      ->required()
      ->delimiter(',')
      ->allow_extra_args(false); // one value per --y: do not swallow the positional files
  cmd->add_option("--group", args->group, "text column splitting rows into series (e.g. branch)");
  cmd->add_option("--label", args->chart.labels, "legend label per table, in order (repeat)")
      ->allow_extra_args(false);
  auto* p = cmd->add_flag("--points", args->points, "markers only");
  auto* l = cmd->add_flag("--lines", args->lines, "lines only (default: lines and markers)");
  p->excludes(l);
  cmd->add_flag("--xlog", args->chart.x_log, "logarithmic x axis (e.g. suction)");
  cmd->add_flag("--ylog", args->chart.y_log, "logarithmic y axis (e.g. relative error)");
  cmd->add_option("--title", args->title, "figure title");
  cmd->add_option("--y-label", args->y_label,
                  "y-axis title instead of the columns' (e.g. when several share one axis)");
  add_figure_output_options(*cmd, args->output, 1600, 1200);
  cmd->callback([args, &action] { action = [args] { run(*args); }; });
}

} // namespace pendular::render::cli
