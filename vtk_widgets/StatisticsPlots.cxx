#include "StatisticsPlots.h"

#include "OffscreenRender.h"
#include "PngFile.h"

#include "hair/analysis/Statistics.h"
#include "hair/core/Error.h"

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <cstdio>
#include <filesystem>
#include <numeric>

namespace follicle
{
namespace
{
/// @p v with 3 significant digits.
std::string shortNumber(double v)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3g", v);
  return buffer;
}

Histogram histogramOf(const char* name,
  const std::string& title,
  const char* xLabel,
  const hair::LengthSummary& v)
{
  const std::size_t n = std::accumulate(v.histogram.begin(), v.histogram.end(), std::size_t{ 0 });
  const double binWidth =
    v.histogram.empty() ? 0.0 : (v.max - v.min) / static_cast<double>(v.histogram.size());
  // What a reader of the plot needs to weigh it: how many strands, their mean, the bins' width.
  const std::string caption = title + "\nN = " + std::to_string(n) +
    ", mean = " + shortNumber(v.mean) + ", bin width = " + shortNumber(binWidth);
  return { name, caption, xLabel, v.min, v.max, v.histogram };
}
} // namespace

std::vector<Histogram> statisticsHistograms(const hair::GroomStatistics& s)
{
  std::vector<Histogram> out;
  out.push_back(histogramOf("length", "Strand length", "length (object units)", s.length));
  if (s.hasRootAngles)
  {
    out.push_back(histogramOf(
      "root_angle", "Root direction to the surface normal", "angle (degrees)", s.rootAngle));
  }
  out.push_back(histogramOf(
    "curvature", "Mean curvature along strands", "curvature (1 / object unit)", s.curvature));
  return out;
}

vtkSmartPointer<vtkChartXY> makeHistogramChart(const Histogram& h)
{
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> x;
  x->SetName(h.xLabel.c_str());
  vtkNew<vtkDoubleArray> y;
  y->SetName("strands");
  table->AddColumn(x);
  table->AddColumn(y);
  const std::size_t bins = h.counts.size();
  table->SetNumberOfRows(static_cast<vtkIdType>(bins));
  const double width =
    bins > 0 && h.max > h.min ? (h.max - h.min) / static_cast<double>(bins) : 1.0;
  for (std::size_t i = 0; i < bins; ++i)
  {
    table->SetValue(static_cast<vtkIdType>(i), 0, h.min + (static_cast<double>(i) + 0.5) * width);
    table->SetValue(static_cast<vtkIdType>(i), 1, static_cast<double>(h.counts[i]));
  }
  auto chart = vtkSmartPointer<vtkChartXY>::New();
  chart->SetTitle(h.title);
  chart->GetTitleProperties()->SetFontSize(16);
  chart->SetBarWidthFraction(0.9f);
  vtkPlot* bars = chart->AddPlot(vtkChart::BAR);
  bars->SetInputData(table, 0, 1);
  bars->SetColor(70, 110, 180, 255);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(h.xLabel);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("strands");
  return chart;
}

vtkSmartPointer<vtkImageData> renderHistogram(const Histogram& histogram, int width, int height)
{
  if (width <= 0 || height <= 0)
  {
    throw hair::Error("plot size must be positive");
  }
  requireDisplay("plotting");
  vtkNew<vtkContextView> view;
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view->GetScene()->AddItem(makeHistogramChart(histogram));
  vtkRenderWindow* window = view->GetRenderWindow();
  setUpOffscreen(window, width, height);
  return captureImage(window);
}

std::vector<std::string> writeStatisticsPlots(const hair::GroomStatistics& statistics,
  const std::string& folder,
  int width,
  int height)
{
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (!std::filesystem::is_directory(folder, ec))
  {
    throw hair::Error(folder + ": cannot make the folder for the plots");
  }
  std::vector<std::string> written;
  for (const Histogram& h : statisticsHistograms(statistics))
  {
    const std::string path = (std::filesystem::path(folder) / (h.name + ".png")).string();
    writePngAtomically(renderHistogram(h, width, height), path);
    written.push_back(path);
  }
  return written;
}
} // namespace follicle
