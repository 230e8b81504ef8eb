#pragma once
/**
 * @file StatisticsPlots.h
 * @brief Histogram plots of strand statistics with VTK's chart classes (vtkChartXY bars),
 * rendered off-screen to PNG; the application can show the same charts in a vtkContextView.
 *
 * Rendering needs an X display (OffscreenRender.h; run under xvfb-run).
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include <vtkSmartPointer.h>

#include <cstddef>
#include <string>
#include <vector>

class vtkChartXY;
class vtkImageData;

namespace hair
{
struct GroomStatistics;
} // namespace hair

namespace follicle
{
/// Counts in equal bins over [min, max].
struct Histogram
{
  std::string name;   ///< file stem: "length", "root_angle", "curvature"
  std::string title;  ///< chart title
  std::string xLabel; ///< quantity and unit
  double min = 0.0;
  double max = 1.0;
  std::vector<std::size_t> counts;
};

/// The histograms of @p statistics: strand length, root angle to the normal (only where it was
/// measured), curvature; each title states N, the mean and the bin width.
VTKHAIRWIDGETS_EXPORT std::vector<Histogram> statisticsHistograms(
  const hair::GroomStatistics& statistics);

/// A bar chart of @p histogram (bin centres on x, counts on y), for any vtkContextView.
VTKHAIRWIDGETS_EXPORT vtkSmartPointer<vtkChartXY> makeHistogramChart(const Histogram& histogram);

/// The chart rendered off-screen, @p width × @p height RGB, rows bottom-up.
/// @throws hair::Error without an X display or for a size ≤ 0.
VTKHAIRWIDGETS_EXPORT vtkSmartPointer<vtkImageData> renderHistogram(const Histogram& histogram,
  int width = 640,
  int height = 400);

/**
 * Writes `<name>.png` for every histogram of @p statistics into @p folder (made if missing),
 * atomically; returns the paths written.
 * @throws hair::Error naming the folder or file on failure.
 */
VTKHAIRWIDGETS_EXPORT std::vector<std::string> writeStatisticsPlots(
  const hair::GroomStatistics& statistics,
  const std::string& folder,
  int width = 640,
  int height = 400);
} // namespace follicle
