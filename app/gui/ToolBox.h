#pragma once
/**
 * @file ToolBox.h
 * @brief The dock on the left: tool, brush size, strength and falloff, each brush's values,
 * the growth-time slider and live previews of the three maps.
 */
#include "ModelView.h"

#include "hair/brush/BrushStroke.h"
#include "hair/style/Style.h"

#include <QWidget>

#include <glm/vec2.hpp>

#include <array>
#include <memory>
#include <vector>

class QButtonGroup;
class QFormLayout;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QTimer;

namespace follicle::gui
{
class ColourWheel;

/**
 * @class ToolBox
 * @brief Edits brush settings; shows the maps. Emits what changed; holds no session.
 */
class ToolBox : public QWidget
{
  Q_OBJECT
public:
  explicit ToolBox(QWidget* parent = nullptr);

  /// The tool and, for the brush tool, which brush.
  Tool tool() const { return tool_; }
  const hair::BrushSettings& settings() const { return settings_; }
  /// Sets the controls (signals are emitted as if the user had changed them).
  void setSettings(const hair::BrushSettings& settings);
  void selectBrush(hair::BrushKind kind);
  void selectTool(Tool tool);
  /// Grows or shrinks the radius by @p factor (the [ and ] keys).
  void scaleRadius(double factor);

  /// The growth time range of the slider, and its value (no signal).
  void setGrowthTime(float time, float maxTime);
  /// Redraws the map previews from @p style.
  void showMaps(const hair::Style& style);

  ColourWheel* colourWheel() const { return wheel_; }
  /// The three map previews, for the window to place (a dock of their own).
  QWidget* mapPreviews() const { return maps_; }
  QSlider* timeSlider() const { return time_; }

signals:
  void toolChanged();
  void settingsChanged();
  void growthTimeChanged(float time);

private:
  QSlider* addSlider(QFormLayout* form,
    const QString& label,
    float value,
    void (*apply)(hair::BrushSettings&, float));
  void updateEnabled();

  Tool tool_ = Tool::Brush;
  hair::BrushSettings settings_;
  QButtonGroup* tools_ = nullptr;
  QDoubleSpinBox* radius_ = nullptr;
  QSlider* strength_ = nullptr;
  QSlider* falloff_ = nullptr;
  QSlider* density_ = nullptr;
  QSlider* length_ = nullptr;
  QSlider* growthRate_ = nullptr;
  QSlider* combStrength_ = nullptr;
  ColourWheel* wheel_ = nullptr;
  QSlider* time_ = nullptr;
  QPushButton* play_ = nullptr;
  QTimer* playTimer_ = nullptr;
  float maxTime_ = 1.0f;
  QLabel* previews_[3] = { nullptr, nullptr, nullptr };
  /// The chart borders the previews draw (mapping kind Atlas), kept for the atlas they are of.
  std::shared_ptr<const hair::Atlas> bordersOf_;
  std::vector<std::array<glm::vec2, 2>> borders_;
  QWidget* maps_ = nullptr;
  QWidget* placementBox_ = nullptr;
  QWidget* colourBox_ = nullptr;
  QWidget* combBox_ = nullptr;
};
} // namespace follicle::gui
