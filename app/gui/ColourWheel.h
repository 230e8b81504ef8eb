#pragma once
/**
 * @file ColourWheel.h
 * @brief A colour wheel: a hue–saturation disc
 * (hue around, saturation outwards) and a value slider beneath it.
 */
#include <QColor>
#include <QWidget>

class QSlider;

namespace follicle::gui
{
class HueSaturationDisc;

/**
 * @class ColourWheel
 * @brief Picks a colour: click or drag on the disc for hue and saturation, slide for value.
 */
class ColourWheel : public QWidget
{
  Q_OBJECT
public:
  explicit ColourWheel(QWidget* parent = nullptr);
  QColor colour() const { return colour_; }

public slots:
  void setColour(const QColor& colour);

signals:
  void colourChanged(const QColor& colour);

private:
  void update(float hue, float saturation, float value);

  HueSaturationDisc* disc_;
  QSlider* value_;
  QWidget* swatch_;
  QColor colour_;
};
} // namespace follicle::gui
