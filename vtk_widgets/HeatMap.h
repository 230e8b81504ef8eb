#pragma once
/**
 * @file HeatMap.h
 * @brief A per-face scalar (mapping distortion, achieved density) painted on the surface with
 * a colour legend: actors for a view, or an off-screen render to PNG.
 *
 * The application shows the same scene as a view mode: makeHeatMapScene() gives the surface
 * actor, its lookup table and the legend; add both actors to a renderer.
 * Off-screen rendering needs an X display (OffscreenRender.h; run under xvfb-run).
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkActor;
class vtkImageData;
class vtkLookupTable;
class vtkScalarBarActor;

namespace hair
{
struct DistortionReport;
struct TriangleMesh;
} // namespace hair

namespace follicle
{
/// Which per-face number of a hair::DistortionReport a heat map shows.
enum class HeatMapMetric
{
  AreaLog2,    ///< log2 of normalised texture area over surface area (diverging, 0 = none)
  StretchL2,   ///< Sander's L2 stretch (1 = none)
  StretchLinf, ///< Sander's L∞ stretch (1 = none)
  Angle,       ///< σ1 / σ2 (1 = conformal)
  Folds        ///< 0 fine, 1 flipped, 2 overlapping, 3 both
};

/// How a heat map is coloured: a diverging blue–white–red scale centred on `centre`, or a
/// sequential white–red one from `range[0]`.
struct HeatMapScale
{
  std::array<double, 2> range{ 0.0, 1.0 };
  bool diverging = false;
  std::string title;
  /// How the range was chosen, for the legend when values lie outside it ("±p95": "clamped at
  /// ±p95"); empty: the legend says "values beyond [a, b] clamped".
  std::string clampNote;
};

/**
 * The legend's title for @p values on @p scale: scale.title, with a last line saying that
 * values are clamped when any (not NaN) lies outside scale.range, and only then.
 */
VTKHAIRWIDGETS_EXPORT std::string heatMapLegendTitle(const std::vector<float>& values,
  const HeatMapScale& scale);

/// The per-face values of @p metric in @p report (shape #F; NaN for degenerate faces).
VTKHAIRWIDGETS_EXPORT std::vector<float> heatMapValues(const hair::DistortionReport& report,
  HeatMapMetric metric);

/// The scale that suits @p metric for @p report: ranges from its 95th percentiles (the values
/// beyond them shown in the end colours, which the legend then says).
VTKHAIRWIDGETS_EXPORT HeatMapScale heatMapScale(const hair::DistortionReport& report,
  HeatMapMetric metric);

/// What a view needs to show a heat map: the coloured surface, the shared lookup table (NaN
/// faces grey), and the legend (a vtkScalarBarActor on the right).
struct HeatMapScene
{
  vtkSmartPointer<vtkActor> surface;
  vtkSmartPointer<vtkLookupTable> lookupTable;
  vtkSmartPointer<vtkScalarBarActor> legend;
};

/**
 * The actors showing @p faceValues (one per face of @p mesh) on @p mesh with @p scale.
 * @throws hair::Error when faceValues.size() differs from the number of faces.
 */
VTKHAIRWIDGETS_EXPORT HeatMapScene makeHeatMapScene(const hair::TriangleMesh& mesh,
  const std::vector<float>& faceValues,
  const HeatMapScale& scale);

struct HeatMapOptions
{
  HeatMapMetric metric = HeatMapMetric::AreaLog2;
  int width = 800;
  int height = 800;
  std::string view = "front"; ///< as RenderOptions::view
  double zoom = 1.0;
  std::array<double, 3> background{ 0.1, 0.1, 0.12 };
};

/**
 * Renders the scene of makeHeatMapScene() off-screen, the camera framing the mesh from
 * options.view; returns RGB rows bottom-up.
 * @throws hair::Error for bad options or no X display.
 */
VTKHAIRWIDGETS_EXPORT vtkSmartPointer<vtkImageData> renderHeatMap(const hair::TriangleMesh& mesh,
  const std::vector<float>& faceValues,
  const HeatMapScale& scale,
  const HeatMapOptions& options);

/// renderHeatMap() of options.metric in @p report, written atomically to @p pngPath.
VTKHAIRWIDGETS_EXPORT void renderHeatMapToPng(const hair::TriangleMesh& mesh,
  const hair::DistortionReport& report,
  const HeatMapOptions& options,
  const std::string& pngPath);

/// renderHeatMap() of any per-face values, written atomically to @p pngPath.
VTKHAIRWIDGETS_EXPORT void renderHeatMapToPng(const hair::TriangleMesh& mesh,
  const std::vector<float>& faceValues,
  const HeatMapScale& scale,
  const HeatMapOptions& options,
  const std::string& pngPath);

} // namespace follicle
