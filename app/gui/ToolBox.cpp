#include "ToolBox.h"

#include "ColourWheel.h"
#include "SessionScene.h"

#include "hair/mapping/Atlas.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QImage>
#include <QLabel>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QSlider>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

namespace follicle::gui
{
namespace
{
constexpr int kSliderSteps = 1000;

/// The length brush's factor from its slider's 0..1: 0.5 .. 2, 1 (no change) in the middle.
float lengthFactorOf(float slider)
{
  return 0.5f * std::pow(4.0f, slider);
}
float sliderOfLengthFactor(float factor)
{
  return std::log(std::clamp(factor, 0.5f, 2.0f) / 0.5f) / std::log(4.0f);
}

struct ToolEntry
{
  const char* label;
  const char* key;
  Tool tool;
  hair::BrushKind brush;
};
constexpr ToolEntry kTools[] = {
  { "Placement", "P", Tool::Brush, hair::BrushKind::Placement },
  { "Colour", "C", Tool::Brush, hair::BrushKind::Colour },
  { "Comb", "B", Tool::Brush, hair::BrushKind::Comb },
  { "Eraser", "E", Tool::Brush, hair::BrushKind::Eraser },
  { "Smooth", "M", Tool::Brush, hair::BrushKind::Smooth },
  { "Puff", "U", Tool::Brush, hair::BrushKind::Puff },
  { "Cut", "X", Tool::Brush, hair::BrushKind::Cut },
  { "Length", "L", Tool::Brush, hair::BrushKind::Length },
  { "Curl", "R", Tool::Brush, hair::BrushKind::Curl },
  { "Clump", "K", Tool::Brush, hair::BrushKind::Clump },
  { "Stiffness", "G", Tool::Brush, hair::BrushKind::Stiffness },
  { "Thickness", "T", Tool::Brush, hair::BrushKind::Thickness },
  { "Ageing", "A", Tool::Brush, hair::BrushKind::Ageing },
  { "Strand", "S", Tool::Strand, hair::BrushKind::Placement },
  { "Navigate", "N", Tool::Navigate, hair::BrushKind::Placement },
};

struct MirrorEntry
{
  const char* label;
  MirrorMode mode;
};
constexpr MirrorEntry kMirrors[] = {
  { "Off", MirrorMode::Off },
  { "Left / right (mapping)", MirrorMode::Mapping },
  { "Across X", MirrorMode::X },
  { "Across Y", MirrorMode::Y },
  { "Across Z", MirrorMode::Z },
};

QImage previewImage(const hair::Image& image)
{
  QImage out(image.width(), image.height(), QImage::Format_RGB888);
  const int channels = image.channels();
  for (int y = 0; y < image.height(); ++y)
  {
    // Map row 0 is v = 0, at the bottom; images run top-down.
    uchar* row = out.scanLine(image.height() - 1 - y);
    for (int x = 0; x < image.width(); ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        const float v = image.at(x, y, channels >= 3 ? c : 0);
        row[3 * x + c] =
          static_cast<uchar>(std::lround(std::clamp(std::isnan(v) ? 0.0f : v, 0.0f, 1.0f) * 255));
      }
    }
  }
  return out;
}
} // namespace

ToolBox::ToolBox(QWidget* parent)
  : QWidget(parent)
{
  auto* layout = new QVBoxLayout(this);
  buildToolGroup(layout);
  buildBrushGroup(layout);
  // Right under the brush: only the active map brush's box shows, where it is seen unscrolled.
  buildShapeGroups(layout);
  buildPlacementGroup(layout);
  buildColourGroup(layout);
  buildCombGroup(layout);
  buildLengthGroup(layout);
  buildGrowthGroup(layout);
  buildMapPreviews();
  layout->addStretch(1);
  updateEnabled();
  showSize();
  showLength();
}

void ToolBox::buildToolGroup(QVBoxLayout* layout)
{
  auto* toolBox = new QGroupBox(tr("Tool"), this);
  auto* toolGrid = new QGridLayout(toolBox);
  tools_ = new QButtonGroup(this);
  tools_->setExclusive(true);
  for (int i = 0; i < static_cast<int>(std::size(kTools)); ++i)
  {
    auto* button = new QToolButton(toolBox);
    button->setText(tr(kTools[i].label));
    button->setToolTip(tr("%1 (%2)").arg(tr(kTools[i].label), kTools[i].key));
    button->setCheckable(true);
    button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    button->setObjectName(QString("tool-%1").arg(QString(kTools[i].label).toLower()));
    tools_->addButton(button, i);
    toolGrid->addWidget(button, i / 3, i % 3);
  }
  tools_->button(0)->setChecked(true);
  connect(tools_,
    &QButtonGroup::idClicked,
    this,
    [this](int id)
    {
      tool_ = kTools[id].tool;
      if (tool_ == Tool::Brush)
      {
        settings_.kind = kTools[id].brush;
      }
      updateEnabled();
      emit toolChanged();
    });
  layout->addWidget(toolBox);
}

void ToolBox::buildBrushGroup(QVBoxLayout* layout)
{
  auto* brushBox = new QGroupBox(tr("Brush"), this);
  auto* brushForm = new QFormLayout(brushBox);
  sizeMode_ = new QComboBox(brushBox);
  sizeMode_->setObjectName("size-mode");
  sizeMode_->addItem(tr("% of the model"));
  sizeMode_->addItem(tr("pixels on screen"));
  sizeMode_->setToolTip(tr("A radius relative to the model's size (its bounding box), or a "
                           "fixed size on screen whatever the zoom"));
  connect(sizeMode_,
    qOverload<int>(&QComboBox::activated),
    this,
    [this](int index)
    {
      size_.mode = index == 0 ? BrushSize::Mode::Model : BrushSize::Mode::Screen;
      showSize();
      emit settingsChanged();
    });
  radius_ = new QDoubleSpinBox(brushBox);
  radius_->setObjectName("radius");
  radius_->setDecimals(2);
  radius_->setKeyboardTracking(false);
  radius_->setToolTip(tr("Brush radius ([ and ] to change)"));
  connect(radius_,
    qOverload<double>(&QDoubleSpinBox::valueChanged),
    this,
    [this](double v)
    {
      if (size_.mode == BrushSize::Mode::Model)
      {
        size_.fraction = v / 100.0;
      }
      else
      {
        size_.pixels = v;
      }
      showSize();
      emit settingsChanged();
    });
  radiusUnits_ = new QLabel(brushBox);
  radiusUnits_->setObjectName("radius-units");
  brushForm->addRow(tr("Size"), sizeMode_);
  brushForm->addRow(tr("Radius"), radius_);
  brushForm->addRow(QString(), radiusUnits_);
  strength_ = addSlider(brushForm,
    tr("Strength"),
    settings_.strength,
    [](hair::BrushSettings& s, float v) { s.strength = v; });
  falloff_ = addSlider(brushForm,
    tr("Falloff"),
    settings_.falloff,
    [](hair::BrushSettings& s, float v) { s.falloff = v; });
  mirrorBox_ = new QComboBox(brushBox);
  mirrorBox_->setObjectName("mirror");
  for (const MirrorEntry& m : kMirrors)
  {
    mirrorBox_->addItem(tr(m.label), static_cast<int>(m.mode));
  }
  mirrorBox_->setToolTip(tr("Paint every stroke mirrored too: left and right of the mapping's "
                            "front (a face), or across a plane through the model's centre"));
  connect(mirrorBox_,
    qOverload<int>(&QComboBox::activated),
    this,
    [this](int index)
    {
      mirror_ = kMirrors[index].mode;
      emit settingsChanged();
    });
  brushForm->addRow(tr("Mirror"), mirrorBox_);
  layout->addWidget(brushBox);
}

void ToolBox::buildPlacementGroup(QVBoxLayout* layout)
{
  auto* placement = new QGroupBox(tr("Placement brush"), this);
  placementBox_ = placement;
  auto* placementForm = new QFormLayout(placement);
  density_ = addSlider(placementForm,
    tr("Density"),
    settings_.density,
    [](hair::BrushSettings& s, float v) { s.density = v; });
  length_ = addSlider(placementForm,
    tr("Length"),
    settings_.length,
    [](hair::BrushSettings& s, float v) { s.length = v; });
  connect(length_, &QSlider::valueChanged, this, [this] { showLength(); });
  lengthUnits_ = new QLabel(placement);
  lengthUnits_->setObjectName("length-units");
  placementForm->addRow(QString(), lengthUnits_);
  growthRate_ = addSlider(placementForm,
    tr("Growth rate"),
    settings_.growthRate,
    [](hair::BrushSettings& s, float v) { s.growthRate = v; });
  layout->addWidget(placement);
}

void ToolBox::buildColourGroup(QVBoxLayout* layout)
{
  auto* colour = new QGroupBox(tr("Colour brush"), this);
  colourBox_ = colour;
  auto* colourLayout = new QVBoxLayout(colour);
  wheel_ = new ColourWheel(colour);
  colourLayout->addWidget(wheel_);
  connect(wheel_,
    &ColourWheel::colourChanged,
    this,
    [this](const QColor& c)
    {
      settings_.colour = glm::vec3(static_cast<float>(c.redF()),
        static_cast<float>(c.greenF()),
        static_cast<float>(c.blueF()));
      emit settingsChanged();
    });
  layout->addWidget(colour);
}

void ToolBox::buildCombGroup(QVBoxLayout* layout)
{
  auto* comb = new QGroupBox(tr("Comb brush"), this);
  combBox_ = comb;
  auto* combForm = new QFormLayout(comb);
  combStrength_ = addSlider(combForm,
    tr("Comb strength"),
    settings_.combStrength,
    [](hair::BrushSettings& s, float v) { s.combStrength = v; });
  combForm->addRow(new QLabel(tr("Faster strokes comb more."), comb));
  layout->addWidget(comb);
}

void ToolBox::buildLengthGroup(QVBoxLayout* layout)
{
  auto* box = new QGroupBox(tr("Cut and length brushes"), this);
  lengthBox_ = box;
  auto* form = new QFormLayout(box);
  cutLength_ = addSlider(form,
    tr("Cut to"),
    settings_.cutLength,
    [](hair::BrushSettings& s, float v) { s.cutLength = v; });
  connect(cutLength_, &QSlider::valueChanged, this, [this] { showLength(); });
  cutUnits_ = new QLabel(box);
  cutUnits_->setObjectName("cut-units");
  form->addRow(QString(), cutUnits_);
  lengthFactor_ = addSlider(form,
    tr("Length factor"),
    sliderOfLengthFactor(settings_.lengthFactor),
    [](hair::BrushSettings& s, float v) { s.lengthFactor = lengthFactorOf(v); });
  connect(lengthFactor_, &QSlider::valueChanged, this, [this] { showLength(); });
  factorLabel_ = new QLabel(box);
  factorLabel_->setObjectName("length-factor-value");
  form->addRow(QString(), factorLabel_);
  auto* note = new QLabel(tr("Cut: down to this length at most. Length: times the factor per "
                             "stamp, by Strength."),
    box);
  note->setWordWrap(true);
  form->addRow(note);
  layout->addWidget(box);
}

void ToolBox::buildShapeGroups(QVBoxLayout* layout)
{
  // One box per map brush, shown only while its brush is the tool (the toolbox is tall enough).
  const auto box = [this, layout](const QString& title, const char* name)
  {
    auto* group = new QGroupBox(title, this);
    group->setObjectName(name);
    layout->addWidget(group);
    return group;
  };
  QGroupBox* curl = box(tr("Curl brush"), "curl-box");
  auto* curlForm = new QFormLayout(curl);
  curlRadius_ = addSlider(curlForm,
    tr("Curl radius"),
    settings_.curlRadius,
    [](hair::BrushSettings& s, float v) { s.curlRadius = v; });
  curlFrequency_ = addSlider(curlForm,
    tr("Curl frequency"),
    settings_.curlFrequency,
    [](hair::BrushSettings& s, float v) { s.curlFrequency = v; });
  frizz_ = addSlider(
    curlForm, tr("Frizz"), settings_.frizz, [](hair::BrushSettings& s, float v) { s.frizz = v; });
  auto* curlNote = new QLabel(tr("Shares of the style's max curl radius, frequency and frizz "
                                 "(Style panel, Growth)."),
    curl);
  curlNote->setWordWrap(true);
  curlForm->addRow(curlNote);
  shapeBoxes_[0] = { hair::BrushKind::Curl, curl };

  QGroupBox* clump = box(tr("Clump brush"), "clump-box");
  auto* clumpForm = new QFormLayout(clump);
  clumpStrength_ = addSlider(clumpForm,
    tr("Clump strength"),
    settings_.clumpStrength,
    [](hair::BrushSettings& s, float v) { s.clumpStrength = v; });
  clumpSize_ = addSlider(clumpForm,
    tr("Clump size"),
    settings_.clumpSize,
    [](hair::BrushSettings& s, float v) { s.clumpSize = v; });
  auto* clumpNote = new QLabel(tr("Strength 1: tips meet their clump's centre strand. Size: "
                                  "share of the style's max clump radius."),
    clump);
  clumpNote->setWordWrap(true);
  clumpForm->addRow(clumpNote);
  shapeBoxes_[1] = { hair::BrushKind::Clump, clump };

  QGroupBox* stiffness = box(tr("Stiffness brush"), "stiffness-box");
  auto* stiffnessForm = new QFormLayout(stiffness);
  stiffness_ = addSlider(stiffnessForm,
    tr("Stiffness"),
    settings_.stiffness,
    [](hair::BrushSettings& s, float v) { s.stiffness = v; });
  auto* stiffnessNote = new QLabel(
    tr("Share of the style's max stiffness: stiffer strands bend less (gel)."), stiffness);
  stiffnessNote->setWordWrap(true);
  stiffnessForm->addRow(stiffnessNote);
  shapeBoxes_[2] = { hair::BrushKind::Stiffness, stiffness };

  QGroupBox* thickness = box(tr("Thickness brush"), "thickness-box");
  auto* thicknessForm = new QFormLayout(thickness);
  rootWidth_ = addSlider(thicknessForm,
    tr("Root width"),
    settings_.rootWidth,
    [](hair::BrushSettings& s, float v) { s.rootWidth = v; });
  tipShare_ = addSlider(thicknessForm,
    tr("Tip share"),
    settings_.tipShare,
    [](hair::BrushSettings& s, float v) { s.tipShare = v; });
  auto* thicknessNote = new QLabel(
    tr("Root width: share of the style's max width; tip: share of the root width."), thickness);
  thicknessNote->setWordWrap(true);
  thicknessForm->addRow(thicknessNote);
  shapeBoxes_[3] = { hair::BrushKind::Thickness, thickness };

  QGroupBox* ageing = box(tr("Ageing brush"), "ageing-box");
  auto* ageingLayout = new QVBoxLayout(ageing);
  ageingWheel_ = new ColourWheel(ageing);
  ageingWheel_->setObjectName("ageing-wheel");
  ageingWheel_->setColour(
    QColor::fromRgbF(settings_.ageingColour.x, settings_.ageingColour.y, settings_.ageingColour.z));
  ageingLayout->addWidget(ageingWheel_);
  connect(ageingWheel_,
    &ColourWheel::colourChanged,
    this,
    [this](const QColor& c)
    {
      settings_.ageingColour = glm::vec3(static_cast<float>(c.redF()),
        static_cast<float>(c.greenF()),
        static_cast<float>(c.blueF()));
      emit settingsChanged();
    });
  auto* ageingNote =
    new QLabel(tr("The colour strands turn to by the style's ageing time."), ageing);
  ageingNote->setWordWrap(true);
  ageingLayout->addWidget(ageingNote);
  shapeBoxes_[4] = { hair::BrushKind::Ageing, ageing };
}

void ToolBox::buildGrowthGroup(QVBoxLayout* layout)
{
  auto* growth = new QGroupBox(tr("Growth over time"), this);
  auto* growthLayout = new QGridLayout(growth);
  time_ = new QSlider(Qt::Horizontal, growth);
  time_->setObjectName("time");
  time_->setRange(0, kSliderSteps);
  time_->setToolTip(tr("Growth time: length grows by the growth-rate map"));
  play_ = new QPushButton(tr("Play"), growth);
  play_->setObjectName("play");
  play_->setCheckable(true);
  timeNote_ = new QLabel(growth);
  timeNote_->setObjectName("time-note");
  timeNote_->setWordWrap(true);
  playTimer_ = new QTimer(this);
  playTimer_->setInterval(40);
  connect(time_,
    &QSlider::valueChanged,
    this,
    [this](int v) { emit growthTimeChanged(maxTime_ * static_cast<float>(v) / kSliderSteps); });
  connect(play_,
    &QPushButton::toggled,
    this,
    [this](bool on)
    {
      if (on && time_->value() >= time_->maximum())
      {
        time_->setValue(0);
      }
      play_->setText(on ? tr("Pause") : tr("Play"));
      on ? playTimer_->start() : playTimer_->stop();
    });
  connect(playTimer_,
    &QTimer::timeout,
    this,
    [this]
    {
      const int next = time_->value() + kSliderSteps / 100;
      time_->setValue(std::min(next, time_->maximum()));
      if (next >= time_->maximum())
      {
        play_->setChecked(false);
      }
    });
  growthLayout->addWidget(time_, 0, 0);
  growthLayout->addWidget(play_, 0, 1);
  growthLayout->addWidget(timeNote_, 1, 0, 1, 2);
  layout->addWidget(growth);
}

void ToolBox::buildMapPreviews()
{
  auto* maps = new QWidget(this);
  maps_ = maps;
  auto* mapGrid = new QGridLayout(maps);
  const char* names[kPreviews] = { "Placement", "Colour", "Comb" };
  for (std::size_t i = 0; i < std::size(hair::kOptionalMaps); ++i)
  {
    names[3 + i] = hair::mapName(hair::kOptionalMaps[i]);
  }
  for (int i = 0; i < kPreviews; ++i)
  {
    QString name = QString(names[i]);
    name[0] = name[0].toUpper();
    previews_[i] = new QLabel(maps);
    previews_[i]->setFixedSize(104, 104);
    previews_[i]->setScaledContents(true);
    previews_[i]->setFrameShape(QFrame::Box);
    previews_[i]->setObjectName(QString("preview-%1").arg(name.toLower()));
    previewNames_[i] = new QLabel(tr(name.toUtf8().constData()), maps);
    // Three a row: the three maps every style has, then the optional ones it has.
    mapGrid->addWidget(previews_[i], 2 * (i / 3), i % 3);
    mapGrid->addWidget(previewNames_[i], 2 * (i / 3) + 1, i % 3, Qt::AlignHCenter);
    previews_[i]->setVisible(i < 3);
    previewNames_[i]->setVisible(i < 3);
  }
  // Spare height below the previews, not between a preview and its name.
  mapGrid->setRowStretch(2 * ((kPreviews + 2) / 3), 1);
}

QSlider* ToolBox::addSlider(QFormLayout* form,
  const QString& label,
  float value,
  void (*apply)(hair::BrushSettings&, float))
{
  auto* slider = new QSlider(Qt::Horizontal, this);
  slider->setRange(0, kSliderSteps);
  slider->setValue(static_cast<int>(std::lround(value * kSliderSteps)));
  slider->setObjectName(label.toLower().replace(' ', '-'));
  connect(slider,
    &QSlider::valueChanged,
    this,
    [this, apply](int v)
    {
      apply(settings_, static_cast<float>(v) / kSliderSteps);
      emit settingsChanged();
    });
  form->addRow(label, slider);
  return slider;
}

hair::BrushSettings ToolBox::settings() const
{
  hair::BrushSettings s = settings_;
  // A screen-space radius becomes object units where a stroke presses (ModelView); until then
  // the model-relative radius stands for it.
  s.radius = static_cast<float>(size_.fraction * static_cast<double>(surfaceSize_));
  return s;
}

void ToolBox::showSize()
{
  const QSignalBlocker block(radius_);
  sizeMode_->setCurrentIndex(size_.mode == BrushSize::Mode::Model ? 0 : 1);
  if (size_.mode == BrushSize::Mode::Model)
  {
    radius_->setRange(0.05, 50.0);
    radius_->setSingleStep(0.25);
    radius_->setSuffix(tr(" %"));
    radius_->setValue(100.0 * size_.fraction);
    radiusUnits_->setText(tr("= %1 units on the model")
                            .arg(size_.fraction * static_cast<double>(surfaceSize_), 0, 'g', 3));
  }
  else
  {
    radius_->setRange(2.0, 1000.0);
    radius_->setSingleStep(2.0);
    radius_->setSuffix(tr(" px"));
    radius_->setValue(size_.pixels);
    radiusUnits_->setText(tr("the size on the model follows the zoom"));
  }
}

void ToolBox::showLength()
{
  lengthUnits_->setText(tr("= %1 units (max length %2)")
                          .arg(static_cast<double>(settings_.length * maxLength_), 0, 'g', 3)
                          .arg(static_cast<double>(maxLength_), 0, 'g', 3));
  cutUnits_->setText(
    tr("= %1 units").arg(static_cast<double>(settings_.cutLength * maxLength_), 0, 'g', 3));
  factorLabel_->setText(
    tr("× %1 per full stamp").arg(static_cast<double>(settings_.lengthFactor), 0, 'f', 2));
}

void ToolBox::setModelScale(float surfaceSize, float maxLength)
{
  surfaceSize_ = std::max(surfaceSize, 1e-6f);
  maxLength_ = maxLength;
  showSize();
  showLength();
  emit settingsChanged();
}

void ToolBox::setBrushSize(const BrushSize& size)
{
  size_ = size;
  showSize();
  emit settingsChanged();
}

void ToolBox::setMirror(MirrorMode mode)
{
  mirror_ = mode;
  for (int i = 0; i < static_cast<int>(std::size(kMirrors)); ++i)
  {
    if (kMirrors[i].mode == mode)
    {
      mirrorBox_->setCurrentIndex(i);
    }
  }
  emit settingsChanged();
}

void ToolBox::updateEnabled()
{
  const bool brush = tool_ == Tool::Brush;
  placementBox_->setEnabled(
    (brush && settings_.kind == hair::BrushKind::Placement) || tool_ == Tool::Strand);
  colourBox_->setEnabled(
    (brush && settings_.kind == hair::BrushKind::Colour) || tool_ == Tool::Strand);
  combBox_->setEnabled(brush && settings_.kind == hair::BrushKind::Comb);
  lengthBox_->setEnabled(
    brush && (settings_.kind == hair::BrushKind::Cut || settings_.kind == hair::BrushKind::Length));
  for (const ShapeBox& shape : shapeBoxes_)
  {
    shape.box->setVisible(brush && settings_.kind == shape.kind);
  }
}

void ToolBox::setSettings(const hair::BrushSettings& settings)
{
  settings_ = settings;
  size_.mode = BrushSize::Mode::Model;
  size_.fraction = static_cast<double>(settings.radius) / static_cast<double>(surfaceSize_);
  showSize();
  strength_->setValue(static_cast<int>(std::lround(settings.strength * kSliderSteps)));
  falloff_->setValue(static_cast<int>(std::lround(settings.falloff * kSliderSteps)));
  density_->setValue(static_cast<int>(std::lround(settings.density * kSliderSteps)));
  length_->setValue(static_cast<int>(std::lround(settings.length * kSliderSteps)));
  growthRate_->setValue(static_cast<int>(std::lround(settings.growthRate * kSliderSteps)));
  combStrength_->setValue(static_cast<int>(std::lround(settings.combStrength * kSliderSteps)));
  cutLength_->setValue(static_cast<int>(std::lround(settings.cutLength * kSliderSteps)));
  lengthFactor_->setValue(
    static_cast<int>(std::lround(sliderOfLengthFactor(settings.lengthFactor) * kSliderSteps)));
  for (const auto& [slider, value] : { std::pair{ curlRadius_, settings.curlRadius },
         std::pair{ curlFrequency_, settings.curlFrequency },
         std::pair{ frizz_, settings.frizz },
         std::pair{ clumpStrength_, settings.clumpStrength },
         std::pair{ clumpSize_, settings.clumpSize },
         std::pair{ stiffness_, settings.stiffness },
         std::pair{ rootWidth_, settings.rootWidth },
         std::pair{ tipShare_, settings.tipShare } })
  {
    slider->setValue(static_cast<int>(std::lround(value * kSliderSteps)));
  }
  ageingWheel_->setColour(
    QColor::fromRgbF(settings.ageingColour.x, settings.ageingColour.y, settings.ageingColour.z));
  wheel_->setColour(QColor::fromRgbF(settings.colour.x, settings.colour.y, settings.colour.z));
  // The sliders round to their steps: keep the exact values asked for.
  settings_ = settings;
  showLength();
  selectBrush(settings.kind);
  emit settingsChanged();
}

void ToolBox::selectBrush(hair::BrushKind kind)
{
  for (int i = 0; i < static_cast<int>(std::size(kTools)); ++i)
  {
    if (kTools[i].tool == Tool::Brush && kTools[i].brush == kind)
    {
      tools_->button(i)->setChecked(true);
    }
  }
  tool_ = Tool::Brush;
  settings_.kind = kind;
  updateEnabled();
  emit toolChanged();
}

void ToolBox::selectTool(Tool tool)
{
  if (tool == Tool::Brush)
  {
    selectBrush(settings_.kind);
    return;
  }
  for (int i = 0; i < static_cast<int>(std::size(kTools)); ++i)
  {
    if (kTools[i].tool == tool)
    {
      tools_->button(i)->setChecked(true);
    }
  }
  tool_ = tool;
  updateEnabled();
  emit toolChanged();
}

QString ToolBox::toolName() const
{
  for (const ToolEntry& t : kTools)
  {
    if (t.tool == tool_ && (tool_ != Tool::Brush || t.brush == settings_.kind))
    {
      const QString what = tool_ == Tool::Brush ? tr("%1 brush").arg(tr(t.label))
        : tool_ == Tool::Strand                 ? tr("Single strands")
                                                : tr("Navigate");
      return tr("%1 (%2)").arg(what, t.key);
    }
  }
  return {};
}

void ToolBox::scaleRadius(double factor)
{
  if (size_.mode == BrushSize::Mode::Model)
  {
    size_.fraction = std::clamp(size_.fraction * factor, 0.0005, 0.5);
  }
  else
  {
    size_.pixels = std::clamp(size_.pixels * factor, 2.0, 1000.0);
  }
  showSize();
  emit settingsChanged();
}

void ToolBox::setGrowthTime(float time, float maxTime, bool grows)
{
  maxTime_ = std::max(maxTime, 1e-3f);
  const QSignalBlocker block(time_);
  time_->setValue(
    static_cast<int>(std::lround(std::clamp(time / maxTime_, 0.0f, 1.0f) * kSliderSteps)));
  timeNote_->setText(grows ? tr("time %1 of %2")
                               .arg(static_cast<double>(time), 0, 'g', 3)
                               .arg(static_cast<double>(maxTime_), 0, 'g', 3)
                           : tr("This style does not grow with time: set its maximum growth "
                                "rate in the Style panel."));
}

void ToolBox::showMaps(const hair::Style& style)
{
  const SurfaceLayer layers[3] = {
    SurfaceLayer::Placement, SurfaceLayer::Colour, SurfaceLayer::Comb
  };
  // On an atlas the previews show its charts: their borders, thin, over the maps.
  const bool charts = style.mapping.kind == hair::MappingKind::Atlas && style.atlas;
  if (charts && bordersOf_ != style.atlas)
  {
    bordersOf_ = style.atlas;
    borders_ = hair::atlasBorderSegments(style.atlas->mesh);
  }
  for (int i = 0; i < kPreviews; ++i)
  {
    // The optional maps as they are stored (curl: radius, frequency, frizz as RGB; clump:
    // strength red, size green; stiffness
    // grey; thickness: root width red, tip share green; ageing: its colours), shown when there.
    const hair::Image image = i < 3
      ? displayImage(style, layers[i])
      : hair::mapImage(style, hair::kOptionalMaps[static_cast<std::size_t>(i - 3)]);
    if (i >= 3)
    {
      previews_[i]->setVisible(!image.empty());
      previewNames_[i]->setVisible(!image.empty());
    }
    if (image.empty())
    {
      previews_[i]->clear();
      continue;
    }
    QImage preview = previewImage(image);
    if (charts)
    {
      // Drawn at four times the label's size, so that the lines survive its scaling.
      preview = preview.scaled(416, 416, Qt::KeepAspectRatio, Qt::FastTransformation);
      QPainter painter(&preview);
      painter.setRenderHint(QPainter::Antialiasing);
      painter.setPen(QPen(QColor(255, 255, 255, 200), 2.0));
      const double w = preview.width();
      const double h = preview.height();
      for (const auto& segment : borders_)
      {
        painter.drawLine(QPointF(segment[0].x * w, (1.0 - segment[0].y) * h),
          QPointF(segment[1].x * w, (1.0 - segment[1].y) * h));
      }
    }
    previews_[i]->setPixmap(QPixmap::fromImage(preview));
  }
}
} // namespace follicle::gui
