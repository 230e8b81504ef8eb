#include "HeatMap.h"

#include "CameraViews.h"
#include "MeshConversion.h"
#include "OffscreenRender.h"
#include "PngFile.h"

#include "hair/core/Error.h"
#include "hair/mapping/Distortion.h"
#include "hair/surface/TriangleMesh.h"

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace follicle
{
namespace
{
constexpr int kTableSize = 256;

/// 3 significant digits: a legend's bound.
std::string shortNumber(double v)
{
  std::ostringstream out;
  out << std::setprecision(3) << v;
  return out.str();
}
} // namespace

std::string heatMapLegendTitle(const std::vector<float>& values, const HeatMapScale& scale)
{
  const double lo = scale.range[0];
  const double hi = scale.range[1] > lo ? scale.range[1] : lo + 1.0; // as the lookup table
  // NaN is neither below nor above (it is drawn grey); infinities are clamped.
  const bool below = std::any_of(values.begin(), values.end(), [lo](float v) { return v < lo; });
  const bool above = std::any_of(values.begin(), values.end(), [hi](float v) { return v > hi; });
  if (!below && !above)
  {
    return scale.title;
  }
  // The note names the upper end of a sequential scale ("p95") or both ends of a diverging one
  // ("±p95"): values below a sequential scale's start are said with the numbers.
  const bool noteCovers =
    !scale.clampNote.empty() && (!below || scale.clampNote.rfind("±", 0) == 0);
  const std::string note = noteCovers
    ? "clamped at " + scale.clampNote
    : "values beyond [" + shortNumber(lo) + ", " + shortNumber(hi) + "] clamped";
  return scale.title.empty() ? note : scale.title + "\n" + note;
}

std::vector<float> heatMapValues(const hair::DistortionReport& report, HeatMapMetric metric)
{
  switch (metric)
  {
    case HeatMapMetric::AreaLog2:
      return report.areaLog2;
    case HeatMapMetric::StretchL2:
      return report.stretchL2;
    case HeatMapMetric::StretchLinf:
      return report.stretchLinf;
    case HeatMapMetric::Angle:
      return report.angle;
    case HeatMapMetric::Folds:
      break;
  }
  std::vector<float> folds(report.flags.size());
  for (std::size_t f = 0; f < folds.size(); ++f)
  {
    folds[f] = ((report.flags[f] & hair::kFaceFlipped) ? 1.0f : 0.0f) +
      ((report.flags[f] & hair::kFaceOverlapping) ? 2.0f : 0.0f);
  }
  return folds;
}

HeatMapScale heatMapScale(const hair::DistortionReport& report, HeatMapMetric metric)
{
  HeatMapScale scale;
  const auto upper = [](double p95) { return std::isfinite(p95) ? std::max(p95, 1.1) : 2.0; };
  const auto note = [](double p95) { return std::isfinite(p95) && p95 >= 1.1 ? "p95" : ""; };
  switch (metric)
  {
    case HeatMapMetric::AreaLog2:
    {
      const double p95 = report.areaLog2Abs.p95;
      const double m = std::isfinite(p95) ? std::max(p95, 0.1) : 1.0;
      scale.range = { -m, m };
      scale.clampNote = std::isfinite(p95) && p95 >= 0.1 ? "±p95" : "";
      scale.diverging = true;
      scale.title = "log2 area\n(texture/surface)";
      break;
    }
    case HeatMapMetric::StretchL2:
      scale.range = { 1.0, upper(report.stretchL2Summary.p95) };
      scale.clampNote = note(report.stretchL2Summary.p95);
      scale.title = "L2 stretch";
      break;
    case HeatMapMetric::StretchLinf:
      scale.range = { 1.0, upper(report.stretchLinfSummary.p95) };
      scale.clampNote = note(report.stretchLinfSummary.p95);
      scale.title = "Linf stretch";
      break;
    case HeatMapMetric::Angle:
      scale.range = { 1.0, upper(report.angleSummary.p95) };
      scale.clampNote = note(report.angleSummary.p95);
      scale.title = "angle distortion\n(s1/s2)";
      break;
    case HeatMapMetric::Folds:
      scale.range = { 0.0, 3.0 };
      scale.title = "1 flipped\n2 overlapping";
      break;
  }
  return scale;
}

HeatMapScene makeHeatMapScene(const hair::TriangleMesh& mesh,
  const std::vector<float>& faceValues,
  const HeatMapScale& scale)
{
  if (faceValues.size() != mesh.faces.size())
  {
    throw hair::Error("heat map: " + std::to_string(faceValues.size()) + " values for " +
      std::to_string(mesh.faces.size()) + " faces");
  }
  vtkSmartPointer<vtkPolyData> data = toPolyData(mesh);
  auto values = vtkSmartPointer<vtkFloatArray>::New();
  values->SetName("heat");
  values->SetNumberOfValues(static_cast<vtkIdType>(faceValues.size()));
  for (std::size_t f = 0; f < faceValues.size(); ++f)
  {
    values->SetValue(static_cast<vtkIdType>(f), faceValues[f]);
  }
  data->GetCellData()->SetScalars(values);

  HeatMapScene scene;
  scene.lookupTable = vtkSmartPointer<vtkLookupTable>::New();
  vtkLookupTable* table = scene.lookupTable;
  table->SetNumberOfTableValues(kTableSize);
  const double lo = scale.range[0];
  const double hi = scale.range[1] > lo ? scale.range[1] : lo + 1.0;
  table->SetTableRange(lo, hi);
  for (int i = 0; i < kTableSize; ++i)
  {
    const double t = static_cast<double>(i) / (kTableSize - 1);
    double rgb[3];
    if (scale.diverging)
    {
      // Blue (texture squeezed: sparse hair per area) – white – red (stretched: dense).
      if (t < 0.5)
      {
        const double s = t / 0.5;
        rgb[0] = 0.23 + 0.77 * s;
        rgb[1] = 0.30 + 0.70 * s;
        rgb[2] = 0.75 + 0.25 * s;
      }
      else
      {
        const double s = (t - 0.5) / 0.5;
        rgb[0] = 1.0 - 0.29 * s;
        rgb[1] = 1.0 - 0.98 * s;
        rgb[2] = 1.0 - 0.85 * s;
      }
    }
    else
    {
      // White – yellow – red – dark red.
      rgb[0] = t < 0.75 ? 1.0 : 1.0 - (t - 0.75) * 1.6;
      rgb[1] = std::max(0.0, 1.0 - 1.3 * t);
      rgb[2] = std::max(0.0, 1.0 - 2.5 * t);
    }
    table->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  table->SetNanColor(0.45, 0.45, 0.45, 1.0);
  table->SetUseAboveRangeColor(0);
  table->SetUseBelowRangeColor(0);

  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->SetLookupTable(table);
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToMapScalars();
  mapper->UseLookupTableScalarRangeOn();
  mapper->ScalarVisibilityOn();
  scene.surface = vtkSmartPointer<vtkActor>::New();
  scene.surface->SetMapper(mapper);
  scene.surface->GetProperty()->SetAmbient(0.35);
  scene.surface->GetProperty()->SetDiffuse(0.65);

  scene.legend = vtkSmartPointer<vtkScalarBarActor>::New();
  scene.legend->SetLookupTable(table);
  scene.legend->SetTitle(heatMapLegendTitle(faceValues, scale).c_str());
  scene.legend->SetNumberOfLabels(5);
  scene.legend->SetPosition(0.8, 0.1);
  scene.legend->SetWidth(0.14);
  scene.legend->SetHeight(0.8);
  scene.legend->GetTitleTextProperty()->SetFontSize(12);
  scene.legend->GetLabelTextProperty()->SetFontSize(12);
  scene.legend->UnconstrainedFontSizeOn();
  return scene;
}

vtkSmartPointer<vtkImageData> renderHeatMap(const hair::TriangleMesh& mesh,
  const std::vector<float>& faceValues,
  const HeatMapScale& scale,
  const HeatMapOptions& options)
{
  if (options.width <= 0 || options.height <= 0 || !(options.zoom > 0.0))
  {
    throw hair::Error("heat map size and zoom must be positive");
  }
  const ViewDirection view = viewDirection(options.view);
  requireDisplay("rendering");
  const HeatMapScene scene = makeHeatMapScene(mesh, faceValues, scale);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(options.background[0], options.background[1], options.background[2]);
  renderer->AddActor(scene.surface);
  renderer->AddActor2D(scene.legend);
  double bounds[6];
  scene.surface->GetBounds(bounds);
  frameBounds(renderer, bounds, view, options.zoom * 0.9); // room for the legend

  vtkSmartPointer<vtkRenderWindow> window = makeOffscreenWindow(options.width, options.height);
  window->AddRenderer(renderer);
  return captureImage(window);
}

void renderHeatMapToPng(const hair::TriangleMesh& mesh,
  const std::vector<float>& faceValues,
  const HeatMapScale& scale,
  const HeatMapOptions& options,
  const std::string& pngPath)
{
  vtkSmartPointer<vtkImageData> image = renderHeatMap(mesh, faceValues, scale, options);
  writePngAtomically(image, pngPath);
}

void renderHeatMapToPng(const hair::TriangleMesh& mesh,
  const hair::DistortionReport& report,
  const HeatMapOptions& options,
  const std::string& pngPath)
{
  renderHeatMapToPng(mesh,
    heatMapValues(report, options.metric),
    heatMapScale(report, options.metric),
    options,
    pngPath);
}
} // namespace follicle
