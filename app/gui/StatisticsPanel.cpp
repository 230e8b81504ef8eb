#include "StatisticsPanel.h"

#include "StatisticsPlots.h"

#include <QElapsedTimer>
#include <QLabel>
#include <QLocale>
#include <QPainter>
#include <QVBoxLayout>

#include <algorithm>

namespace follicle::gui
{
/// A bar chart of one histogram, painted (the same bins as the CLI's VTK charts).
class HistogramView : public QWidget
{
public:
  explicit HistogramView(QWidget* parent)
    : QWidget(parent)
  {
    setMinimumHeight(90);
  }
  void setHistogram(Histogram histogram)
  {
    histogram_ = std::move(histogram);
    update();
  }

protected:
  void paintEvent(QPaintEvent*) override
  {
    QPainter painter(this);
    painter.fillRect(rect(), palette().base());
    const QRect area = rect().adjusted(4, 16, -4, -14);
    painter.setPen(palette().text().color());
    painter.drawText(rect().adjusted(4, 0, -4, 0),
      Qt::AlignTop | Qt::AlignLeft,
      QString::fromStdString(histogram_.title));
    painter.drawText(rect().adjusted(4, 0, -4, 0),
      Qt::AlignBottom | Qt::AlignLeft,
      QString::number(histogram_.min, 'g', 3));
    painter.drawText(rect().adjusted(4, 0, -4, 0),
      Qt::AlignBottom | Qt::AlignRight,
      QString::number(histogram_.max, 'g', 3));
    if (histogram_.counts.empty())
    {
      return;
    }
    const std::size_t peak = std::max<std::size_t>(
      1, *std::max_element(histogram_.counts.begin(), histogram_.counts.end()));
    const double barWidth =
      static_cast<double>(area.width()) / static_cast<double>(histogram_.counts.size());
    for (std::size_t i = 0; i < histogram_.counts.size(); ++i)
    {
      const double h =
        area.height() * static_cast<double>(histogram_.counts[i]) / static_cast<double>(peak);
      painter.fillRect(
        QRectF(
          area.left() + static_cast<double>(i) * barWidth + 1, area.bottom() - h, barWidth - 2, h),
        QColor(200, 130, 70));
    }
  }

private:
  Histogram histogram_;
};

StatisticsPanel::StatisticsPanel(QWidget* parent)
  : QWidget(parent)
  , numbers_(new QLabel(this))
{
  auto* layout = new QVBoxLayout(this);
  numbers_->setTextFormat(Qt::RichText);
  numbers_->setObjectName("statistics-numbers");
  layout->addWidget(numbers_);
  for (HistogramView*& view : histograms_)
  {
    view = new HistogramView(this);
    layout->addWidget(view);
  }
  layout->addStretch(1);
}

void StatisticsPanel::refresh(const StylingSession& session)
{
  if (!session.ready())
  {
    return;
  }
  QElapsedTimer timer;
  timer.start();
  hair::StatisticsOptions options;
  options.bins = 24;
  statistics_ = hair::computeStatistics(session.groom(), session.grower(), options);
  const double ms = static_cast<double>(timer.nsecsElapsed()) / 1e6;
  const hair::GroomStatistics& s = statistics_;
  const QLocale locale;
  const auto count = [&](std::size_t n) { return locale.toString(static_cast<qulonglong>(n)); };
  QString text =
    QString("<table>"
            "<tr><td>strands</td><td align=right>%1</td></tr>"
            "<tr><td>single strands</td><td align=right>%2</td></tr>"
            "<tr><td>nodes</td><td align=right>%3</td></tr>"
            "<tr><td>expected by the maps</td><td align=right>%4</td></tr>"
            "<tr><td>length min / mean / max</td><td align=right>%5 / %6 / %7</td></tr>"
            "<tr><td>root angle mean</td><td align=right>%8°</td></tr>")
      .arg(count(s.strands),
        count(s.singleStrands),
        count(s.nodes),
        locale.toString(s.expectedStrands, 'f', 0))
      .arg(s.length.min, 0, 'f', 2)
      .arg(s.length.mean, 0, 'f', 2)
      .arg(s.length.max, 0, 'f', 2)
      .arg(s.rootAngle.mean, 0, 'f', 1);
  // Counted by exact tests, not by the field collision uses: what is really inside.
  text +=
    QString("<tr><td>nodes inside the surface</td><td align=right>%1</td></tr>"
            "<tr><td>nodes inside the volume</td><td align=right>%2</td></tr>"
            "<tr><td>penetrating nodes</td><td align=right>%3</td></tr>")
      .arg(count(s.insideSurfaceNodes), count(s.insideVolumeNodes), count(s.penetratingNodes));
  if (s.density.blocks > 0)
  {
    text += QString("<tr><td>density achieved / requested</td><td align=right>%1 / %2</td></tr>"
                    "<tr><td>density RMSE (relative)</td><td align=right>%3 %</td></tr>")
              .arg(s.density.achievedPerArea, 0, 'f', 2)
              .arg(s.density.requestedPerArea, 0, 'f', 2)
              .arg(100.0 * s.density.rmseRelative, 0, 'f', 1);
  }
  if (s.hasWidths)
  {
    text += QString("<tr><td>root / tip width mean</td><td align=right>%1 / %2</td></tr>")
              .arg(s.rootWidth.mean, 0, 'g', 3)
              .arg(s.tipWidth.mean, 0, 'g', 3);
  }
  if (s.curledStrands > 0)
  {
    // Measured from the nodes, not the curl map's request.
    text += QString("<tr><td>curled strands</td><td align=right>%1</td></tr>"
                    "<tr><td>curl radius / pitch mean</td><td align=right>%2 / %3</td></tr>")
              .arg(count(s.curledStrands))
              .arg(s.curlRadius.mean, 0, 'g', 3)
              .arg(s.curlPitch.mean, 0, 'g', 3);
  }
  if (s.hasClumps)
  {
    text += QString("<tr><td>clumps, members mean</td><td align=right>%1, %2</td></tr>"
                    "<tr><td>clump radius root / tip</td><td align=right>%3 / %4</td></tr>")
              .arg(count(s.clumps))
              .arg(s.clumpMembers.mean, 0, 'f', 1)
              .arg(s.clumpRootRadius.mean, 0, 'g', 3)
              .arg(s.clumpTipRadius.mean, 0, 'g', 3);
  }
  text += QString("<tr><td>memory</td><td align=right>%1 MB</td></tr>"
                  "<tr><td>computed in</td><td align=right>%2 ms</td></tr></table>")
            .arg(static_cast<double>(s.memoryBytes) / 1e6, 0, 'f', 1)
            .arg(ms, 0, 'f', 1);
  numbers_->setText(text);
  const std::vector<Histogram> histograms = statisticsHistograms(s);
  for (std::size_t i = 0; i < 3; ++i)
  {
    histograms_[i]->setHistogram(i < histograms.size() ? histograms[i] : Histogram{});
  }
}
} // namespace follicle::gui
