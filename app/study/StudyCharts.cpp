#include "StudyCharts.h"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <map>
#include <stdexcept>

#include "study/ParetoFront.h"

namespace penumbra::charts {

namespace {

struct SeriesStyle {
  const char* method;
  const char* label;
  std::array<unsigned char, 3> colour;
  int marker;
};

// Colour-blind-safe (Okabe–Ito) colours, one per method family.
const SeriesStyle kStyles[] = {
    {"exact-incremental", "exact, incremental", {0, 114, 178}, vtkPlotPoints::DIAMOND},
    {"exact-full", "exact, from scratch", {86, 180, 233}, vtkPlotPoints::DIAMOND},
    {"refined", "exact mesh, refined (per tolerance)", {0, 158, 115}, vtkPlotPoints::CIRCLE},
    {"uniform", "uniform mesh (per spacing)", {230, 159, 0}, vtkPlotPoints::SQUARE},
    {"monte-carlo", "Monte Carlo (per rays per point)", {213, 94, 0}, vtkPlotPoints::CROSS},
    {"reference", "brute-force exact", {204, 121, 167}, vtkPlotPoints::PLUS},
};

vtkSmartPointer<vtkTable> makeTable(const std::vector<std::pair<double, double>>& points) {
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> x, y;
  x->SetName("seconds per frame");
  y->SetName("error");
  for (const auto& [s, e] : points) {
    x->InsertNextValue(s);
    y->InsertNextValue(std::max(e, kErrorFloor));
  }
  table->AddColumn(x);
  table->AddColumn(y);
  return table;
}

}  // namespace

void fillErrorTimeChart(vtkChartXY* chart, const std::vector<study::MethodSummary>& summaries,
                        const std::string& pointSet, const std::string& statistic, const std::string& title) {
  chart->ClearPlots();
  std::vector<study::TimeErrorPoint> all;
  for (const SeriesStyle& style : kStyles) {
    std::vector<std::pair<double, double>> points;
    for (const study::MethodSummary& s : summaries) {
      if (s.pointSet != pointSet || s.method != style.method || !(s.secondsPerFrame > 0.0)) continue;
      const double error = study::errorOf(s, statistic);
      points.emplace_back(s.secondsPerFrame, error);
      all.push_back({s.secondsPerFrame, std::max(error, kErrorFloor)});
    }
    if (points.empty()) continue;
    // Parameters in order along the series: the line follows them.
    vtkSmartPointer<vtkTable> table = makeTable(points);
    vtkPlot* line = chart->AddPlot(points.size() > 1 ? vtkChart::LINE : vtkChart::POINTS);
    line->SetInputData(table, 0, 1);
    line->SetColor(style.colour[0], style.colour[1], style.colour[2], 255);
    line->SetWidth(2.0);
    line->SetLabel(style.label);
    if (auto* markers = vtkPlotPoints::SafeDownCast(line)) {
      markers->SetMarkerStyle(style.marker);
      markers->SetMarkerSize(10.0);
    }
  }
  const std::vector<int> front = study::paretoFront(all);
  if (front.size() >= 1) {
    std::vector<std::pair<double, double>> points;
    for (int i : front) points.emplace_back(all[static_cast<std::size_t>(i)].seconds, all[static_cast<std::size_t>(i)].error);
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(makeTable(points), 0, 1);
    line->SetColor(0, 0, 0, 255);
    line->SetWidth(1.5);
    line->GetPen()->SetLineType(vtkPen::DASH_LINE);
    line->SetLabel("Pareto front (best error for the time)");
    if (auto* markers = vtkPlotPoints::SafeDownCast(line)) markers->SetMarkerStyle(vtkPlotPoints::NONE);
  }
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(16);
  vtkAxis* x = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* y = chart->GetAxis(vtkAxis::LEFT);
  x->SetTitle("time per frame (s, log)");
  y->SetTitle(statistic + " error / scene maximum (log)");
  x->SetLogScale(true);
  y->SetLogScale(true);
  x->SetBehavior(vtkAxis::AUTO);
  y->SetBehavior(vtkAxis::AUTO);
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart->GetLegend()->GetLabelProperties()->SetFontSize(12);
}

void writeChartPNG(vtkChartXY* chart, const std::string& path, int width, int height) {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
    throw std::runtime_error(path + ": no X display to draw the chart (DISPLAY is not set): run under 'xvfb-run -a'");
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(width, height);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view->GetScene()->AddItem(chart);
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->GetRenderWindow());
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  view->GetScene()->RemoveItem(chart);
  std::ifstream check(path, std::ios::binary);
  if (!check || check.peek() == std::ifstream::traits_type::eof())
    throw std::runtime_error(path + ": writing the chart failed");
}

}  // namespace penumbra::charts
