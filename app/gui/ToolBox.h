#pragma once
/**
 * @file ToolBox.h
 * @brief The dock on the left: tool, brush size (relative to the model or on screen), strength,
 * falloff and mirror, each brush's values, the growth-time slider and live previews of the three
 * maps and of each optional map (curl, clump, stiffness, thickness, ageing) the style has. Each
 * group is built by a function of its own (buildToolGroup(), buildBrushGroup(), ...), so that a
 * group can be added without touching the others.
 */
#include "ModelView.h"

#include "hair/brush/BrushStroke.h"
#include "hair/style/Style.h"

#include <QWidget>

#include <glm/vec2.hpp>

#include <array>
#include <iterator>
#include <memory>
#include <vector>

class QButtonGroup;
class QComboBox;
class QFormLayout;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QTimer;
class QVBoxLayout;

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
  /// The brush's settings, its radius in object units (for a model-relative size).
  hair::BrushSettings settings() const;
  /// Sets the controls (signals are emitted as if the user had changed them). The radius is in
  /// object units; it becomes a model-relative size.
  void setSettings(const hair::BrushSettings& settings);
  void selectBrush(hair::BrushKind kind);
  void selectTool(Tool tool);
  /// Grows or shrinks the radius by @p factor (the [ and ] keys), whichever way it is given.
  void scaleRadius(double factor);
  const BrushSize& brushSize() const { return size_; }
  void setBrushSize(const BrushSize& size);
  /// Where strokes are mirrored.
  MirrorMode mirror() const { return mirror_; }
  void setMirror(MirrorMode mode);

  /// The surface's size (bounding-box diagonal) and the style's maximum length: what the
  /// relative radius and the painted length are shown against in object units.
  void setModelScale(float surfaceSize, float maxLength);

  /// The growth time range of the slider, and its value (no signal). @p grows: whether the
  /// style grows with time at all (max_growth_rate > 0); if not, the slider says so.
  void setGrowthTime(float time, float maxTime, bool grows = true);
  /// Redraws the map previews from @p style.
  void showMaps(const hair::Style& style);
  /// The tool in words, as the status bar shows it ("Comb brush (B)").
  QString toolName() const;

  ColourWheel* colourWheel() const { return wheel_; }
  /// The map previews, for the window to place (a dock of their own).
  QWidget* mapPreviews() const { return maps_; }
  QSlider* timeSlider() const { return time_; }
  QPushButton* playButton() const { return play_; }

signals:
  void toolChanged();
  void settingsChanged();
  void growthTimeChanged(float time);

private:
  void buildToolGroup(QVBoxLayout* layout);
  void buildBrushGroup(QVBoxLayout* layout);
  void buildPlacementGroup(QVBoxLayout* layout);
  void buildColourGroup(QVBoxLayout* layout);
  void buildCombGroup(QVBoxLayout* layout);
  void buildLengthGroup(QVBoxLayout* layout);
  /// The curl, clump, stiffness, thickness and ageing brushes' boxes, each shown for its brush
  /// only.
  void buildShapeGroups(QVBoxLayout* layout);
  void buildGrowthGroup(QVBoxLayout* layout);
  void buildMapPreviews();
  QSlider* addSlider(QFormLayout* form,
    const QString& label,
    float value,
    void (*apply)(hair::BrushSettings&, float));
  void updateEnabled();
  /// Shows the size control for the size's mode and the radius in object units.
  void showSize();
  void showLength();

  Tool tool_ = Tool::Brush;
  hair::BrushSettings settings_;
  BrushSize size_;
  MirrorMode mirror_ = MirrorMode::Off;
  float surfaceSize_ = 24.134f; ///< the default head's diagonal until a surface is shown
  float maxLength_ = 1.0f;
  QButtonGroup* tools_ = nullptr;
  QComboBox* sizeMode_ = nullptr;
  QDoubleSpinBox* radius_ = nullptr;
  QLabel* radiusUnits_ = nullptr;
  QComboBox* mirrorBox_ = nullptr;
  QSlider* strength_ = nullptr;
  QSlider* falloff_ = nullptr;
  QSlider* density_ = nullptr;
  QSlider* length_ = nullptr;
  QLabel* lengthUnits_ = nullptr;
  QSlider* growthRate_ = nullptr;
  QSlider* combStrength_ = nullptr;
  QSlider* cutLength_ = nullptr;
  QLabel* cutUnits_ = nullptr;
  QSlider* lengthFactor_ = nullptr;
  QLabel* factorLabel_ = nullptr;
  ColourWheel* wheel_ = nullptr;
  QSlider* time_ = nullptr;
  QPushButton* play_ = nullptr;
  QLabel* timeNote_ = nullptr;
  QTimer* playTimer_ = nullptr;
  float maxTime_ = 1.0f;
  QSlider* curlRadius_ = nullptr;
  QSlider* curlFrequency_ = nullptr;
  QSlider* frizz_ = nullptr;
  QSlider* clumpStrength_ = nullptr;
  QSlider* clumpSize_ = nullptr;
  QSlider* stiffness_ = nullptr;
  QSlider* rootWidth_ = nullptr;
  QSlider* tipShare_ = nullptr;
  ColourWheel* ageingWheel_ = nullptr;
  struct ShapeBox
  {
    hair::BrushKind kind = hair::BrushKind::Curl;
    QWidget* box = nullptr;
  };
  std::array<ShapeBox, std::size(hair::kOptionalMaps)> shapeBoxes_{};
  /// The three maps every style has, then each of hair::kOptionalMaps (shown when present).
  static constexpr int kPreviews = 3 + static_cast<int>(std::size(hair::kOptionalMaps));
  std::array<QLabel*, kPreviews> previews_{};
  std::array<QLabel*, kPreviews> previewNames_{};
  /// The chart borders the previews draw (mapping kind Atlas), kept for the atlas they are of.
  std::shared_ptr<const hair::Atlas> bordersOf_;
  std::vector<std::array<glm::vec2, 2>> borders_;
  QWidget* maps_ = nullptr;
  QWidget* placementBox_ = nullptr;
  QWidget* colourBox_ = nullptr;
  QWidget* combBox_ = nullptr;
  QWidget* lengthBox_ = nullptr;
};
} // namespace follicle::gui
