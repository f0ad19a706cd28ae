#pragma once
// Charts from post-processed CSV tables: SWCC (Sr–Δu on both branches), c–Sr, <Fcap>–Sr,
// Km at peak–Sr, Km–Δu, the drying/wetting comparison.

#include "chart_figure.hpp"
#include "csv_table.hpp"

#include <optional>
#include <string>
#include <vector>

namespace pendular::render {

struct TableChartOptions {
  std::string x;
  std::vector<std::string> ys;
  // Split rows into series by the values of this text column (e.g. "branch": drying /
  // wetting), in order of first appearance.
  std::optional<std::string> group;
  std::vector<std::string> labels; // one per table; default: the file stem
  ChartSeries::Style style = ChartSeries::Style::LinePoints;
  bool x_log = false, y_log = false;
};

// Throws InputError naming the table and column for unknown columns or non-numbers.
ChartSpec table_chart(const std::vector<Table>& tables, const TableChartOptions& options);

} // namespace pendular::render
