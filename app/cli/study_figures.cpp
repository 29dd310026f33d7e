#include "cli/study_figures.hpp"

#include <algorithm>
#include <map>

#include "offscreen/chart_image.hpp"

namespace soilfabric::cli {

namespace {

constexpr int kWidth = 1000, kHeight = 700;

std::string seriesName(Arrangement a, PackingFill f) {
  return std::string(arrangementName(a)) + ", " + fillName(f) + " fill";
}

// One series per (arrangement, fill) of `value` against Cu, with its spread.
render::Chart againstCu(const std::vector<study::CaseSummary>& cases, const std::string& title,
                        const std::string& y_label, double (*value)(const study::CaseSummary&),
                        double (*spread)(const study::CaseSummary&), bool only_with_zone) {
  render::Chart chart;
  chart.title = title;
  chart.x_label = "coefficient of uniformity Cu (-)";
  chart.y_label = y_label;
  std::map<std::pair<int, int>, render::ChartSeries> series;
  for (const study::CaseSummary& c : cases) {
    if (only_with_zone && c.runs_with_zone == 0) continue;
    render::ChartSeries& s = series[{static_cast<int>(c.arrangement), static_cast<int>(c.fill)}];
    s.name = seriesName(c.arrangement, c.fill);
    s.x.push_back(c.cu);
    s.y.push_back(value(c));
    s.spread.push_back(spread(c));
  }
  int k = 0;
  for (auto& [key, s] : series) {
    s.colour = render::seriesColour(k++);
    chart.series.push_back(std::move(s));
  }
  return chart;
}

}  // namespace

std::vector<std::string> writeStudyFigures(const std::vector<study::CaseSummary>& cases,
                                           const std::string& dir) {
  std::vector<std::string> names;
  auto write = [&](const render::Chart& chart, const std::string& name) {
    render::writePng(dir + "/" + name, render::renderChart(chart, kWidth, kHeight));
    names.push_back(name);
  };
  write(againstCu(
            cases, "Primary fabric by number", "PF share of the particles (%)",
            [](const study::CaseSummary& c) { return 100 * c.pf_number.mean; },
            [](const study::CaseSummary& c) { return 100 * c.pf_number.sd; }, false),
        "pf_number_vs_cu.png");
  write(againstCu(
            cases, "Primary fabric by mass", "PF share of the mass (%)",
            [](const study::CaseSummary& c) { return 100 * c.pf_mass.mean; },
            [](const study::CaseSummary& c) { return 100 * c.pf_mass.sd; }, false),
        "pf_mass_vs_cu.png");
  // The zone as a band from its lower to its upper diameter (means over the runs with one).
  write(againstCu(
            cases, "Overlapping zone (PF and LP coexist)", "diameter (mm)",
            [](const study::CaseSummary& c) { return 0.5e3 * (c.zone_from.mean + c.zone_to.mean); },
            [](const study::CaseSummary& c) { return 0.5e3 * (c.zone_to.mean - c.zone_from.mean); },
            true),
        "overlap_zone_vs_cu.png");

  // Per preset: each interval's share of the PF mass and of the LP mass, one bar series
  // per arrangement and fill.
  std::vector<std::string> presets;
  for (const study::CaseSummary& c : cases)
    if (std::find(presets.begin(), presets.end(), c.preset) == presets.end())
      presets.push_back(c.preset);
  for (const std::string& preset : presets) {
    render::Chart chart;
    chart.title = "Contribution of each interval, " + preset + " (PF solid, LP pale)";
    chart.x_label = "interval d (mm), coarsest left";
    chart.y_label = "share of the PF or LP mass (%)";
    int k = 0;
    for (const study::CaseSummary& c : cases) {
      if (c.preset != preset) continue;
      if (chart.categories.empty()) {
        for (double d : c.interval_d) {
          char text[16];
          // Three digits: neighbouring intervals of a narrow grading differ in the third.
          std::snprintf(text, sizeof text, "%.3g", 1e3 * d);
          chart.categories.push_back(text);
        }
      }
      render::ChartSeries pf, lp;
      pf.name = "PF, " + seriesName(c.arrangement, c.fill);
      lp.name = "LP, " + seriesName(c.arrangement, c.fill);
      for (std::size_t i = 0; i < c.interval_d.size(); ++i) {
        pf.x.push_back(static_cast<double>(i));
        lp.x.push_back(static_cast<double>(i));
        pf.y.push_back(100 * c.pf_mass_share[i]);
        lp.y.push_back(100 * c.lp_mass_share[i]);
      }
      pf.colour = render::seriesColour(k);
      lp.colour = render::blend(render::seriesColour(k), render::kBackgroundColour, 0.55);
      ++k;
      chart.series.push_back(std::move(pf));
      chart.series.push_back(std::move(lp));
    }
    // Room above the tallest bar for the legend, which VTK puts in the top right corner
    // (where the fines' LP bars are tallest): one line of it per series.
    double tallest = 0.0;
    for (const render::ChartSeries& s : chart.series)
      for (double y : s.y) tallest = std::max(tallest, y);
    if (tallest > 0.0) {
      chart.y_max = tallest * (1.15 + 0.1 * static_cast<double>(chart.series.size()));
    }
    write(chart, "contributions_" + preset + ".png");
  }
  return names;
}

}  // namespace soilfabric::cli
