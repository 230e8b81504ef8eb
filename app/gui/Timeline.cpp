#include "Timeline.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProxyStyle>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QTimer>

#include <algorithm>
#include <cmath>

namespace follicle::gui
{
namespace
{
/// A click on the slider's groove goes to that frame (not a page towards it).
class JumpToClick : public QProxyStyle
{
public:
  using QProxyStyle::QProxyStyle;
  int styleHint(StyleHint hint,
    const QStyleOption* option,
    const QWidget* widget,
    QStyleHintReturn* returned) const override
  {
    if (hint == QStyle::SH_Slider_AbsoluteSetButtons)
    {
      return Qt::LeftButton;
    }
    return QProxyStyle::styleHint(hint, option, widget, returned);
  }
};
} // namespace

Timeline::Timeline(QWidget* parent)
  : QWidget(parent)
  , play_(new QPushButton(tr("Play"), this))
  , rest_(new QPushButton(tr("Rest Pose"), this))
  , slider_(new QSlider(Qt::Horizontal, this))
  , label_(new QLabel(this))
  , timer_(new QTimer(this))
{
  play_->setObjectName("animation-play");
  play_->setCheckable(true);
  rest_->setObjectName("animation-rest");
  rest_->setToolTip(tr("Show and grow the rest pose (the mesh as opened)"));
  slider_->setObjectName("animation-slider");
  slider_->setMinimumWidth(240);
  slider_->setPageStep(1);
  auto* jump = new JumpToClick;
  jump->setParent(slider_); // setStyle() does not own it
  slider_->setStyle(jump);
  label_->setObjectName("animation-frame");
  label_->setMinimumWidth(200);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(6, 2, 6, 2);
  layout->addWidget(play_);
  layout->addWidget(rest_);
  layout->addWidget(slider_, 1);
  layout->addWidget(label_);
  // Often enough to catch every frame at kFramesPerSecond; a step with no new frame due does
  // nothing.
  timer_->setInterval(static_cast<int>(500.0 / kFramesPerSecond));
  connect(play_, &QPushButton::toggled, this, [this](bool on) { setPlaying(on); });
  connect(rest_,
    &QPushButton::clicked,
    this,
    [this]
    {
      setPlaying(false);
      emit frameRequested(-1);
    });
  connect(slider_, &QSlider::valueChanged, this, [this](int value) { emit frameRequested(value); });
  connect(slider_, &QSlider::sliderPressed, this, [this] { setPlaying(false); }); // scrubbing
  // A click on the frame the slider already stands at, from the rest pose, shows that frame.
  connect(slider_,
    &QSlider::sliderReleased,
    this,
    [this]
    {
      if (frame_ != slider_->value())
      {
        emit frameRequested(slider_->value());
      }
    });
  connect(timer_, &QTimer::timeout, this, &Timeline::step);
  setFrames({});
}

void Timeline::setFrames(const QStringList& names)
{
  setPlaying(false);
  names_ = names;
  {
    const QSignalBlocker blocker(slider_);
    slider_->setRange(0, std::max(0, frameCount() - 1));
    slider_->setValue(0);
  }
  setEnabled(!names_.isEmpty());
  showFrame(-1);
}

void Timeline::showFrame(int frame)
{
  frame_ = frame;
  if (frame >= 0)
  {
    const QSignalBlocker blocker(slider_);
    slider_->setValue(frame);
  }
  if (names_.isEmpty())
  {
    label_->setText(tr("no animation"));
  }
  else if (frame < 0 || frame >= frameCount())
  {
    label_->setText(tr("rest pose (%1 frames)").arg(frameCount()));
  }
  else
  {
    label_->setText(tr("frame %1/%2 (%3)").arg(frame + 1).arg(frameCount()).arg(names_[frame]));
  }
}

bool Timeline::playing() const
{
  return timer_->isActive();
}

void Timeline::setPlaying(bool on)
{
  on = on && !names_.isEmpty();
  if (on == playing())
  {
    return;
  }
  {
    const QSignalBlocker blocker(play_);
    play_->setChecked(on);
  }
  play_->setText(on ? tr("Pause") : tr("Play"));
  if (on)
  {
    startFrame_ = std::max(0, frame_);
    lastStep_ = 0;
    dropped_ = 0;
    clock_.start();
    timer_->start();
  }
  else
  {
    timer_->stop();
  }
  emit playingChanged(on);
}

void Timeline::step()
{
  // The frame due by the animation's clock: those that fell due while the last one grew and
  // drew are skipped.
  const auto due = static_cast<qint64>(
    std::floor(static_cast<double>(clock_.elapsed()) * kFramesPerSecond / 1000.0));
  if (due == lastStep_ && frame_ >= 0)
  {
    return; // the frame due is on screen
  }
  if (due > lastStep_ + 1)
  {
    dropped_ += static_cast<int>(due - lastStep_ - 1);
  }
  lastStep_ = due;
  const int frame = static_cast<int>((startFrame_ + due) % frameCount());
  emit frameRequested(frame);
}
} // namespace follicle::gui
