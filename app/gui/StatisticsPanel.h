#pragma once
/**
 * @file StatisticsPanel.h
 * @brief The statistics dock: the numbers of `follicle-cli stats` and its histograms (strand
 * length, root angle to the normal, curvature), recomputed after each stroke.
 */
#include "StylingSession.h"

#include "hair/analysis/Statistics.h"

#include <QWidget>

class QLabel;

namespace follicle::gui
{
class HistogramView;

/**
 * @class StatisticsPanel
 * @brief Shows hair::computeStatistics() of a session: counts, density achieved against
 * requested, memory, and follicle::statisticsHistograms() drawn as bar charts.
 */
class StatisticsPanel : public QWidget
{
  Q_OBJECT
public:
  explicit StatisticsPanel(QWidget* parent = nullptr);
  /// Recomputes from @p session (a few tens of milliseconds at 100,000 strands).
  void refresh(const StylingSession& session);
  const hair::GroomStatistics& statistics() const { return statistics_; }

private:
  hair::GroomStatistics statistics_;
  QLabel* numbers_ = nullptr;
  HistogramView* histograms_[3] = { nullptr, nullptr, nullptr };
};
} // namespace follicle::gui
