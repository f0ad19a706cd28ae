#pragma once
// XY charts drawn with VTK's chart classes (vtkChartXY) on the headless window: the
// paper's curves and envelopes. A ChartSpec says what to draw; figure_*.hpp turn run series
// and tables into ChartSpecs.

#include <vtkImageData.h> // complete type: callers pass the returned smart pointer on
#include <vtkSmartPointer.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pendular::render {

class HeadlessWindow;

struct ChartSeries {
  enum class Style { Line, Points, LinePoints };
  std::string label;        // legend text
  std::vector<double> x, y; // displayed units; non-finite points are skipped
  Style style = Style::Line;
  std::optional<std::size_t> colour; // palette index; default: the series' own index
  bool dashed = false;
  bool in_legend = true;
};

struct ChartSpec {
  std::string title, x_label, y_label;
  std::vector<ChartSeries> series;
  bool x_log = false, y_log = false; // log axes drop points <= 0
  bool legend = true;
  // Equal length per unit on both axes (Mohr circles must look like circles).
  bool equal_aspect = false;
  std::optional<std::pair<double, double>> x_range, y_range; // default: fit the data
};

// Draws `spec` into `window` (which must be fresh: the chart fills it) and returns the
// frame. Throws InputError if there is nothing to draw (no series, or no finite point).
vtkSmartPointer<vtkImageData> draw_chart(HeadlessWindow& window, const ChartSpec& spec);

} // namespace pendular::render
