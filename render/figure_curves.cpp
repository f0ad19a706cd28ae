#include "figure_curves.hpp"

#include "errors.hpp"
#include "quantity_labels.hpp"
#include "runfile_reader.hpp"
#include "stage_choice.hpp"

namespace pendular::render {

namespace {

std::string default_label(const std::filesystem::path& file) {
  // runs/<id>/run.h5 -> "<id>"; a file named otherwise -> its stem.
  if (file.filename() == "run.h5" && file.has_parent_path() &&
      !file.parent_path().filename().empty())
    return file.parent_path().filename().string();
  return file.stem().string();
}

} // namespace

ChartSpec curves_chart(const std::vector<RunCurve>& runs, const std::string& x,
                       const std::vector<std::string>& ys, const std::string& stage) {
  if (runs.empty()) throw InputError("no run file given");
  if (ys.empty()) throw InputError("no y column given");
  const AxisQuantity qx = quantity_for(x);
  ChartSpec spec;
  spec.x_label = qx.label;
  for (std::size_t k = 0; k < ys.size(); ++k)
    spec.y_label += (k ? ", " : "") + quantity_for(ys[k]).label;

  for (std::size_t r = 0; r < runs.size(); ++r) {
    const Series series = read_series(runs[r].file);
    const auto& xs = series.column(x);
    const std::optional<int> kept = choose_stage(series, stage); // nullopt: every row
    const auto& st = series.column("stage");
    const std::string run_label =
        runs[r].label.empty() ? default_label(runs[r].file) : runs[r].label;
    for (std::size_t k = 0; k < ys.size(); ++k) {
      const auto& yv = series.column(ys[k]);
      const AxisQuantity qy = quantity_for(ys[k]);
      ChartSeries s;
      s.label = ys.size() > 1 ? run_label + ": " + ys[k] : run_label;
      s.colour = r;
      s.dashed = k > 0; // several y columns: same colour per run, dashes tell them apart
      for (std::size_t i = 0; i < series.rows; ++i) {
        if (kept && static_cast<int>(st[i]) != *kept) continue;
        s.x.push_back(qx.scale * xs[i]);
        s.y.push_back(qy.scale * yv[i]);
      }
      spec.series.push_back(std::move(s));
    }
  }
  spec.legend = runs.size() > 1 || ys.size() > 1;
  return spec;
}

} // namespace pendular::render
