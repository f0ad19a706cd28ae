#include "chart_figure.hpp"

#include "colours.hpp"
#include "errors.hpp"
#include "headless_window.hpp"
#include "png_output.hpp"
#include "ticks.hpp"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRect.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pendular::render {

namespace {

vtkSmartPointer<vtkTable> series_table(const ChartSeries& s, bool x_log, bool y_log) {
  auto x = vtkSmartPointer<vtkDoubleArray>::New();
  x->SetName("x");
  auto y = vtkSmartPointer<vtkDoubleArray>::New();
  y->SetName(s.label.empty() ? "y" : s.label.c_str());
  const std::size_t n = std::min(s.x.size(), s.y.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
    if (x_log && !(s.x[i] > 0)) continue; // a log axis cannot show x <= 0
    if (y_log && !(s.y[i] > 0)) continue;
    x->InsertNextValue(s.x[i]);
    y->InsertNextValue(s.y[i]);
  }
  auto t = vtkSmartPointer<vtkTable>::New();
  t->AddColumn(x);
  t->AddColumn(y);
  return t;
}

void style_axis(vtkAxis* axis, const std::string& title, int font_size) {
  axis->SetTitle(title);
  apply_font(axis->GetTitleProperties(), font_size);
  apply_font(axis->GetLabelProperties(), font_size * 5 / 6);
  axis->GetPen()->SetColor(0, 0, 0, 255);
  axis->GetPen()->SetWidth(std::max(1.0f, font_size / 12.0f));
  axis->GetGridPen()->SetColor(220, 220, 220, 255);
}

struct Bounds {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

// Round ticks over the axis' current range (linear axes only: VTK's log ticks are fine).
void set_round_ticks(vtkAxis* axis, int target) {
  if (axis->GetLogScale()) return;
  auto ticks = vtkSmartPointer<vtkDoubleArray>::New();
  for (double v : nice_ticks(axis->GetMinimum(), axis->GetMaximum(), target))
    ticks->InsertNextValue(v);
  axis->SetCustomTickPositions(ticks);
}

// Pixel length of one unit along an axis, from its end points after a render.
double pixels_per_unit(vtkAxis* axis, bool horizontal) {
  const float* a = axis->GetPoint1();
  const float* b = axis->GetPoint2();
  const double px = horizontal ? std::abs(b[0] - a[0]) : std::abs(b[1] - a[1]);
  return px / (axis->GetMaximum() - axis->GetMinimum());
}

} // namespace

vtkSmartPointer<vtkImageData> draw_chart(HeadlessWindow& window, const ChartSpec& spec) {
  if (spec.series.empty()) throw InputError("chart '" + spec.title + "' has no series to draw");
  const int font_size = std::max(10, window.height() / 40);

  auto chart = vtkSmartPointer<vtkChartXY>::New();
  std::size_t drawn = 0;
  Bounds bx, by;
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const ChartSeries& s = spec.series[k];
    auto table = series_table(s, spec.x_log, spec.y_log);
    if (table->GetNumberOfRows() == 0) continue;
    for (vtkIdType i = 0; i < table->GetNumberOfRows(); ++i) {
      bx.add(table->GetValue(i, 0).ToDouble());
      by.add(table->GetValue(i, 1).ToDouble());
    }
    const bool line = s.style != ChartSeries::Style::Points;
    vtkPlot* plot = chart->AddPlot(line ? vtkChart::LINE : vtkChart::POINTS);
    plot->SetInputData(table, 0, 1);
    const Rgb c = series_colour(s.colour.value_or(k));
    plot->SetColor(static_cast<unsigned char>(255 * c[0]), static_cast<unsigned char>(255 * c[1]),
                   static_cast<unsigned char>(255 * c[2]), 255);
    plot->SetWidth(std::max(2.0f, window.height() / 300.0f));
    plot->SetLabel(s.label);
    plot->SetLegendVisibility(s.in_legend && !s.label.empty());
    if (s.dashed) plot->GetPen()->SetLineType(vtkPen::DASH_LINE);
    if (auto* points = vtkPlotPoints::SafeDownCast(plot)) {
      if (s.style == ChartSeries::Style::Line) {
        points->SetMarkerStyle(vtkPlotPoints::NONE);
      } else {
        points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
        points->SetMarkerSize(std::max(6.0f, window.height() / 90.0f));
      }
    }
    ++drawn;
  }
  if (drawn == 0)
    throw InputError("chart '" + spec.title + "' has no finite data point in any series");

  style_axis(chart->GetAxis(vtkAxis::BOTTOM), spec.x_label, font_size);
  style_axis(chart->GetAxis(vtkAxis::LEFT), spec.y_label, font_size);
  chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(spec.x_log);
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(spec.y_log);
  // Ranges: given, or the data's widened to round values (linear axes); log axes keep
  // VTK's automatic range.
  vtkAxis* ax = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* ay = chart->GetAxis(vtkAxis::LEFT);
  if (spec.x_range || !spec.x_log) {
    const auto [lo, hi] = spec.x_range ? *spec.x_range : nice_range(bx.lo, bx.hi, 8);
    ax->SetBehavior(vtkAxis::FIXED);
    ax->SetRange(lo, hi);
  }
  if (spec.y_range || !spec.y_log) {
    const auto [ylo, yhi] = spec.y_range ? *spec.y_range : nice_range(by.lo, by.hi, 6);
    ay->SetBehavior(vtkAxis::FIXED);
    ay->SetRange(ylo, yhi);
  }
  if (!spec.title.empty()) {
    chart->SetTitle(spec.title);
    apply_font(chart->GetTitleProperties(), font_size * 6 / 5, true);
  }
  chart->SetShowLegend(spec.legend);
  apply_font(chart->GetLegend()->GetLabelProperties(), font_size * 5 / 6);
  chart->GetLegend()->SetLabelSize(font_size * 5 / 6);
  chart->GetLegend()->GetBrush()->SetColor(255, 255, 255, 230);

  // A margin around the chart, so that the title and the last tick labels do not touch the
  // image border.
  const float margin = 0.025f * std::min(window.width(), window.height());
  chart->SetAutoSize(false);
  chart->SetSize(
      vtkRectf(margin, margin, window.width() - 2 * margin, window.height() - 2 * margin));

  auto actor = vtkSmartPointer<vtkContextActor>::New();
  actor->GetScene()->AddItem(chart);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
  renderer->AddActor(actor);
  auto* win = window.window();
  win->SetMultiSamples(4); // smooth lines and markers
  win->AddRenderer(renderer);
  win->Render();

  if (spec.equal_aspect) {
    // Widen whichever axis has more pixels per unit, keeping its minimum; two passes
    // because the new tick labels can change the plot area by a few pixels.
    for (int pass = 0; pass < 2; ++pass) {
      const double px = pixels_per_unit(ax, true), py = pixels_per_unit(ay, false);
      if (!(px > 0 && py > 0)) break;
      vtkAxis* grow = px > py ? ax : ay;
      const double factor = px > py ? px / py : py / px;
      const double lo = grow->GetMinimum(), hi = grow->GetMaximum();
      ax->SetBehavior(vtkAxis::FIXED);
      ay->SetBehavior(vtkAxis::FIXED);
      grow->SetRange(lo, lo + (hi - lo) * factor);
      win->Render();
    }
  }
  set_round_ticks(ax, 8);
  set_round_ticks(ay, 6);
  return capture_frame(win);
}

} // namespace pendular::render
