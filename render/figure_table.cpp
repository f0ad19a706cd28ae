#include "figure_table.hpp"

#include "errors.hpp"
#include "quantity_labels.hpp"

#include <algorithm>
#include <filesystem>

namespace pendular::render {

ChartSpec table_chart(const std::vector<Table>& tables, const TableChartOptions& o) {
  if (tables.empty()) throw InputError("no table given");
  if (o.ys.empty()) throw InputError("no y column given");
  if (!o.labels.empty() && o.labels.size() != tables.size())
    throw InputError(std::to_string(o.labels.size()) + " labels given for " +
                     std::to_string(tables.size()) + " tables");
  const AxisQuantity qx = quantity_for(o.x);
  ChartSpec spec;
  spec.x_label = qx.label;
  spec.x_log = o.x_log;
  spec.y_log = o.y_log;
  for (std::size_t k = 0; k < o.ys.size(); ++k)
    spec.y_label += (k ? ", " : "") + quantity_for(o.ys[k]).label;

  std::size_t colour = 0;
  for (std::size_t t = 0; t < tables.size(); ++t) {
    const Table& table = tables[t];
    const auto xs = table.numbers(o.x);
    std::vector<std::string> groups(xs.size());
    std::vector<std::string> order{""};
    if (o.group) {
      groups = table.text(*o.group);
      order.clear();
      for (const auto& g : groups)
        if (std::find(order.begin(), order.end(), g) == order.end()) order.push_back(g);
    }
    const std::string table_label =
        o.labels.empty()
            ? (tables.size() > 1 ? std::filesystem::path(table.source).stem().string() : "")
            : o.labels[t];
    for (const auto& y : o.ys) {
      const auto ys = table.numbers(y);
      const double sy = quantity_for(y).scale;
      for (const auto& g : order) {
        ChartSeries s;
        std::string label = table_label;
        // Several columns: each series is named by its quantity (with its unit).
        for (const std::string& part : {o.ys.size() > 1 ? quantity_for(y).label : std::string(), g})
          if (!part.empty()) label += (label.empty() ? "" : ", ") + part;
        s.label = label;
        s.style = o.style;
        s.colour = colour++;
        for (std::size_t i = 0; i < xs.size(); ++i) {
          if (groups[i] != g) continue;
          s.x.push_back(qx.scale * xs[i]);
          s.y.push_back(sy * ys[i]);
        }
        spec.series.push_back(std::move(s));
      }
    }
  }
  spec.legend = spec.series.size() > 1;
  return spec;
}

} // namespace pendular::render
