// The network picture's colour bar against the colour map: the bar must read like the
// tubes it explains. Its lower end shows the map's colour for the smallest force of the
// range (force_colour(0)), its upper end the colour for the largest (force_colour(1)), and
// its table, in µN, maps the two ends of the picture's range to those colours.
#include "colours.hpp"
#include "headless_window.hpp"
#include "network_scene.hpp"
#include "png_output.hpp"
#include "png_probe.hpp"
#include "runfile_fixture.hpp"
#include "runfile_reader.hpp"

#include <gtest/gtest.h>

#include <vtkActor2DCollection.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkScalarsToColors.h>

#include <cstdlib>

using namespace pendular::render;
using namespace pendular::render::test;

namespace {

constexpr int W = 480, H = 360;

// Within `tolerance` (0..255) of some colour of the map (sampled finer than the bar's
// 64 bands and the table's 256 entries).
bool map_colour(const std::array<int, 3>& pixel, int tolerance) {
  for (int i = 0; i <= 512; ++i)
    if (near(pixel, force_colour(i / 512.0), tolerance)) return true;
  return false;
}

std::string rgb_text(const std::array<int, 3>& p) {
  return std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]);
}

} // namespace

// Forces 1e-6 and 9e-6 N (two_bridge_snapshot): the default range is theirs. The table
// stores 8-bit colours, so its ends match the map to 1/255. In the picture the bar is the
// only thing drawn right of 85% of the width (the layout keeps the sample left of it); its
// colour strip is the column there with the most map-coloured pixels. 2-D actors are not
// lit, but the bar draws 64 bands, each in the colour of its middle: its end bands are the
// map's colours at 1/128 and 127/128, up to 10 of 255 from the end colours (viridis changes
// by at most 2.52 per unit of t, in red near the top: 2.52/64 of 255 ≈ 10). The two end
// colours differ by 185 in red, so a bar drawn the wrong way up cannot pass.
TEST(ColourBar, EndsShowTheMapsEndColours) {
  unsetenv("DISPLAY");
  const auto dir = fresh_directory("colour-bar");
  const FixtureSnapshot fixture = two_bridge_snapshot();
  write_run_file(dir / "run.h5", {fixture});
  const Snapshot s = read_snapshot(dir / "run.h5", fixture.name);
  NetworkOptions o;
  o.camera = CameraPreset::Front;
  HeadlessWindow window(W, H);
  const NetworkScene scene = add_network_scene(window, s, o);
  write_png_atomically(capture_frame(window.window()), dir / "network.png");
  const Picture picture = read_png(dir / "network.png");
  ASSERT_EQ(scene.force_lo, 1e-6);
  ASSERT_EQ(scene.force_hi, 9e-6);

  // The bar's table: the range in µN, its ends the map's end colours.
  vtkScalarBarActor* bar = nullptr;
  vtkActor2DCollection* actors = scene.renderer->GetActors2D();
  actors->InitTraversal();
  for (vtkActor2D* a = actors->GetNextActor2D(); a; a = actors->GetNextActor2D())
    if (auto* b = vtkScalarBarActor::SafeDownCast(a)) bar = b;
  ASSERT_NE(bar, nullptr);
  vtkScalarsToColors* table = bar->GetLookupTable();
  const double* range = table->GetRange();
  EXPECT_NEAR(range[0], 1.0, 1e-12);
  EXPECT_NEAR(range[1], 9.0, 1e-12);
  double lo_rgb[3], hi_rgb[3];
  table->GetColor(1.0, lo_rgb);
  table->GetColor(9.0, hi_rgb);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(lo_rgb[c], force_colour(0.0)[c], 1.0 / 255);
    EXPECT_NEAR(hi_rgb[c], force_colour(1.0)[c], 1.0 / 255);
  }

  // The strip in the picture.
  const int x0 = static_cast<int>(0.85 * W);
  int strip_x = -1, most = 0;
  for (int x = x0; x < W; ++x) {
    int count = 0;
    for (int y = 0; y < H; ++y) count += map_colour(picture.at(x, y), 6);
    if (count > most) most = count, strip_x = x;
  }
  ASSERT_GT(most, H / 3) << "no colour strip right of x = " << x0;
  int top = 0, bottom = H - 1;
  while (top < H && !map_colour(picture.at(strip_x, top), 6)) ++top;
  while (bottom > top && !map_colour(picture.at(strip_x, bottom), 6)) --bottom;
  const auto low_end = picture.at(strip_x, bottom - 1), high_end = picture.at(strip_x, top + 1);
  EXPECT_TRUE(near(low_end, force_colour(0.0), 10))
      << "lower end (" << strip_x << ", " << bottom - 1 << ") " << rgb_text(low_end);
  EXPECT_TRUE(near(high_end, force_colour(1.0), 10))
      << "upper end (" << strip_x << ", " << top + 1 << ") " << rgb_text(high_end);
}
