#include "ColourWheel.h"

#include <QConicalGradient>
#include <QHBoxLayout>
#include <QMouseEvent>
#include <QPainter>
#include <QRadialGradient>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace follicle::gui
{
/// The disc: hue by angle, saturation by distance from the centre.
class HueSaturationDisc : public QWidget
{
public:
  explicit HueSaturationDisc(QWidget* parent)
    : QWidget(parent)
  {
    setMinimumSize(120, 120);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setFixedHeight(130);
  }
  std::function<void(float, float)> picked;
  float hue = 0.0f;
  float saturation = 0.0f;
  float value = 1.0f;

protected:
  QRectF discRect() const
  {
    const double side = std::min(width(), height()) - 4.0;
    return { (width() - side) / 2.0, (height() - side) / 2.0, side, side };
  }
  void paintEvent(QPaintEvent*) override
  {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const QRectF r = discRect();
    QConicalGradient hues(r.center(), 0.0);
    for (int i = 0; i <= 12; ++i)
    {
      hues.setColorAt(i / 12.0, QColor::fromHsvF(std::fmod(i / 12.0, 1.0), 1.0, value));
    }
    painter.setPen(Qt::NoPen);
    painter.setBrush(hues);
    painter.drawEllipse(r);
    QRadialGradient white(r.center(), r.width() / 2.0);
    white.setColorAt(0.0, QColor::fromHsvF(0.0, 0.0, value));
    white.setColorAt(1.0, QColor::fromHsvF(0.0, 0.0, value, 0.0));
    painter.setBrush(white);
    painter.drawEllipse(r);
    // The marker at the current colour.
    const double angle = hue * 2.0 * std::numbers::pi;
    const QPointF at =
      r.center() + QPointF(std::cos(angle), -std::sin(angle)) * (saturation * r.width() / 2.0);
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(value > 0.5 ? Qt::black : Qt::white, 1.5));
    painter.drawEllipse(at, 4.0, 4.0);
  }
  void mousePressEvent(QMouseEvent* event) override { pick(event->pos()); }
  void mouseMoveEvent(QMouseEvent* event) override
  {
    if (event->buttons() & Qt::LeftButton)
    {
      pick(event->pos());
    }
  }

private:
  void pick(const QPoint& p)
  {
    const QRectF r = discRect();
    const QPointF d = QPointF(p) - r.center();
    const double radius = r.width() / 2.0;
    double angle = std::atan2(-d.y(), d.x()) / (2.0 * std::numbers::pi);
    if (angle < 0.0)
    {
      angle += 1.0;
    }
    const double s = std::min(1.0, std::hypot(d.x(), d.y()) / std::max(radius, 1.0));
    if (picked)
    {
      picked(static_cast<float>(angle), static_cast<float>(s));
    }
  }
};

ColourWheel::ColourWheel(QWidget* parent)
  : QWidget(parent)
  , disc_(new HueSaturationDisc(this))
  , value_(new QSlider(Qt::Horizontal, this))
  , swatch_(new QWidget(this))
{
  value_->setRange(0, 1000);
  value_->setToolTip(tr("Value (brightness)"));
  swatch_->setFixedSize(28, 18);
  swatch_->setAutoFillBackground(true);
  auto* row = new QHBoxLayout;
  row->addWidget(value_);
  row->addWidget(swatch_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(disc_);
  layout->addLayout(row);
  disc_->picked = [this](float h, float s) { update(h, s, disc_->value); };
  connect(value_,
    &QSlider::valueChanged,
    this,
    [this](int v) { update(disc_->hue, disc_->saturation, static_cast<float>(v) / 1000.0f); });
  setColour(QColor::fromRgbF(0.25, 0.17, 0.1));
}

void ColourWheel::setColour(const QColor& colour)
{
  qreal h = 0.0;
  qreal s = 0.0;
  qreal v = 0.0;
  colour.getHsvF(&h, &s, &v);
  // An achromatic colour has no hue (-1): keep the disc's.
  update(
    h < 0.0 ? disc_->hue : static_cast<float>(h), static_cast<float>(s), static_cast<float>(v));
}

void ColourWheel::update(float hue, float saturation, float value)
{
  disc_->hue = hue;
  disc_->saturation = saturation;
  disc_->value = value;
  disc_->update();
  {
    const QSignalBlocker block(value_);
    value_->setValue(static_cast<int>(std::lround(value * 1000.0f)));
  }
  const QColor next = QColor::fromHsvF(hue, saturation, value);
  QPalette palette = swatch_->palette();
  palette.setColor(QPalette::Window, next);
  swatch_->setPalette(palette);
  if (next != colour_)
  {
    colour_ = next;
    emit colourChanged(colour_);
  }
}
} // namespace follicle::gui
