#include "offscreen/chart_image.hpp"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotArea.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include "offscreen/offscreen_renderer.hpp"

namespace soilfabric::render {

namespace {

vtkNew<vtkDoubleArray> column(const char* name, const std::vector<double>& values) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), values[i]);
  return a;
}

void styleAxis(vtkAxis* axis, const std::string& title) {
  axis->SetTitle(title);
  axis->GetTitleProperties()->SetFontSize(16);
  axis->GetTitleProperties()->SetColor(kTextColour.r, kTextColour.g, kTextColour.b);
  axis->GetLabelProperties()->SetFontSize(14);
  axis->GetLabelProperties()->SetColor(kTextColour.r, kTextColour.g, kTextColour.b);
}

}  // namespace

Rgb seriesColour(int index) {
  static const Rgb palette[] = {{0.0, 0.447, 0.698},   {0.835, 0.369, 0.0},   {0.0, 0.620, 0.451},
                                {0.800, 0.475, 0.655}, {0.337, 0.706, 0.914}, {0.902, 0.624, 0.0},
                                {0.941, 0.894, 0.259}, {0.0, 0.0, 0.0}};
  return palette[static_cast<std::size_t>(index) % (sizeof palette / sizeof palette[0])];
}

Image renderChart(const Chart& spec, int width, int height) {
  OffscreenRenderer window(width, height);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(kBackgroundColour.r, kBackgroundColour.g, kBackgroundColour.b);
  window.window()->AddRenderer(renderer);
  vtkNew<vtkContextActor> actor;
  vtkNew<vtkChartXY> chart;
  actor->GetScene()->AddItem(chart);
  actor->GetScene()->SetRenderer(renderer);
  renderer->AddActor(actor);

  chart->SetTitle(spec.title);
  chart->GetTitleProperties()->SetFontSize(18);
  chart->GetTitleProperties()->SetColor(kTextColour.r, kTextColour.g, kTextColour.b);
  chart->SetShowLegend(true);
  chart->GetLegend()->GetLabelProperties()->SetFontSize(14);
  styleAxis(chart->GetAxis(vtkAxis::BOTTOM), spec.x_label);
  styleAxis(chart->GetAxis(vtkAxis::LEFT), spec.y_label);
  const bool bars = !spec.categories.empty();
  if (bars) {
    vtkNew<vtkDoubleArray> positions;
    vtkNew<vtkStringArray> labels;
    for (std::size_t i = 0; i < spec.categories.size(); ++i) {
      positions->InsertNextValue(static_cast<double>(i));
      labels->InsertNextValue(spec.categories[i]);
    }
    chart->GetAxis(vtkAxis::BOTTOM)->SetCustomTickPositions(positions, labels);
    chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
    chart->GetAxis(vtkAxis::BOTTOM)
        ->SetRange(-0.6, static_cast<double>(spec.categories.size()) - 0.4);
  }
  if (spec.y_max > spec.y_min) {
    chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
    chart->GetAxis(vtkAxis::LEFT)->SetRange(spec.y_min, spec.y_max);
  }

  std::vector<vtkSmartPointer<vtkTable>> tables;  // plots keep pointers to their tables
  for (const ChartSeries& s : spec.series) {
    auto table = vtkSmartPointer<vtkTable>::New();
    table->AddColumn(column("x", s.x));
    table->AddColumn(column(s.name.c_str(), s.y));
    tables.push_back(table);
    const auto r = static_cast<unsigned char>(255 * s.colour.r),
               g = static_cast<unsigned char>(255 * s.colour.g),
               b = static_cast<unsigned char>(255 * s.colour.b);
    const bool line = s.x.size() >= 2;  // VTK refuses to draw a line through one point
    if (!s.spread.empty() && !bars && line) {
      std::vector<double> lo(s.y.size()), hi(s.y.size());
      for (std::size_t i = 0; i < s.y.size(); ++i) {
        lo[i] = s.y[i] - s.spread[i];
        hi[i] = s.y[i] + s.spread[i];
      }
      table->AddColumn(column("lo", lo));
      table->AddColumn(column("hi", hi));
      auto* band = vtkPlotArea::SafeDownCast(chart->AddPlot(vtkChart::AREA));
      band->SetInputData(table);
      band->SetInputArray(0, "x");
      band->SetInputArray(1, "lo");
      band->SetInputArray(2, "hi");
      band->SetColor(r, g, b, 60);
      band->SetLabel(s.name + " (spread)");
    }
    if (bars || line) {
      vtkPlot* plot = chart->AddPlot(bars ? vtkChart::BAR : vtkChart::LINE);
      plot->SetInputData(table, 0, 1);
      plot->SetColor(r, g, b, 255);
      plot->SetWidth(bars ? 1.0f : 2.5f);
      plot->SetLabel(s.name);
    }
    if (!bars && (s.points || !line)) {
      vtkPlot* marks = chart->AddPlot(vtkChart::POINTS);
      marks->SetInputData(table, 0, 1);
      marks->SetColor(r, g, b, 255);
      marks->SetWidth(6.0f);
      marks->SetLabel(line ? "" : s.name);
    }
  }
  return window.render();
}

}  // namespace soilfabric::render
