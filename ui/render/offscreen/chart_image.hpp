#pragma once
/// \file
/// Plain 2D charts (lines with spread bands, grouped bars) drawn off-screen with VTK's
/// chart library, for the figures of the study (docs/study.md). No display needed.

#include <string>
#include <vector>

#include "colour_maps.hpp"
#include "image.hpp"

namespace soilfabric::render {

/// One series: y against x, with an optional band y - spread .. y + spread.
struct ChartSeries {
  std::string name;
  std::vector<double> x, y;
  std::vector<double> spread;  ///< Empty: no band.
  Rgb colour;
  bool points = true;  ///< Mark each (x, y).
};

struct Chart {
  std::string title, x_label, y_label;  ///< Labels with their units.
  std::vector<ChartSeries> series;
  /// Bar charts: category names on the x axis (x of a series indexes them) and bars
  /// instead of lines, grouped side by side.
  std::vector<std::string> categories;
  double y_min = 0.0, y_max = 0.0;  ///< Fixed y range when y_max > y_min.
};

/// Renders `chart` at width x height pixels. Throws Error without an off-screen context.
Image renderChart(const Chart& chart, int width, int height);

/// Distinct colours for series 0, 1, 2, ... (colour-blind safe, Okabe and Ito 2008).
Rgb seriesColour(int index);

}  // namespace soilfabric::render
