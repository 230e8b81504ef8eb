#include "StylePanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#ifndef GLM_ENABLE_EXPERIMENTAL
#define GLM_ENABLE_EXPERIMENTAL
#endif
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/euler_angles.hpp>

#include <cmath>
#include <limits>

namespace follicle::gui
{
namespace
{
/// Spin boxes reach past the format's limits on purpose: a value the format refuses is typed,
/// then refused with the format's own message (checkStyleParameters), rather than clamped
/// silently.
constexpr double kLarge = 1e6;
/// growth.max_density has no ceiling of its own (per unit area it depends on the model's units:
/// a head in metres asks for about 10^6): the strand cap and the memory estimate bound the work.
constexpr double kLargeDensity = 1e12;

/**
 * Keeps the wheel for scrolling the panel: a field takes wheel steps only once it has the focus
 * (clicked or tabbed to). Qt's spin and combo boxes take them under the cursor, so scrolling
 * through the panel edited whatever field passed under it (and regrew the groom).
 */
class WheelOnlyWhenFocused : public QObject
{
public:
  using QObject::QObject;

protected:
  bool eventFilter(QObject* watched, QEvent* event) override
  {
    if (event->type() == QEvent::Wheel)
    {
      const auto* widget = qobject_cast<QWidget*>(watched);
      if (widget != nullptr && !widget->hasFocus())
      {
        event->ignore(); // ignored: Qt hands it on to the parents, up to the scroll area
        return true;
      }
    }
    return false;
  }
};

void keepWheelForScrolling(QWidget* field)
{
  field->setFocusPolicy(Qt::StrongFocus);
  field->installEventFilter(new WheelOnlyWhenFocused(field));
}

QDoubleSpinBox* makeNumber(QWidget* parent, double low, double high, int decimals)
{
  auto* box = new QDoubleSpinBox(parent);
  keepWheelForScrolling(box);
  box->setRange(low, high);
  box->setDecimals(decimals);
  box->setSingleStep(std::pow(10.0, -std::min(decimals, 2)));
  box->setKeyboardTracking(false); // a value when entered, not per keystroke
  box->setAccelerated(true);
  // The wide range would make a wide box: the panel's width decides instead.
  box->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  box->setMinimumWidth(56);
  return box;
}

float toFloat(double v)
{
  return static_cast<float>(v);
}
} // namespace

glm::vec3 eulerDegrees(const glm::mat3& axes)
{
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;
  glm::extractEulerAngleXYZ(glm::mat4(axes), x, y, z);
  return glm::degrees(glm::vec3(x, y, z));
}

glm::mat3 axesFromEulerDegrees(const glm::vec3& degrees)
{
  const glm::vec3 r = glm::radians(degrees);
  const glm::mat3 axes(glm::eulerAngleXYZ(r.x, r.y, r.z));
  return axes;
}

StylePanel::StylePanel(QWidget* parent)
  : QWidget(parent)
{
  auto* layout = new QVBoxLayout(this);
  // A refused value is named at the top, where it is seen whatever field was edited.
  message_ = new QLabel(this);
  message_->setObjectName("style-message");
  message_->setWordWrap(true);
  message_->setStyleSheet("color: #e05050;");
  message_->hide();
  layout->addWidget(message_);
  buildGrowth(layout);
  buildMapping(layout);
  buildAppearance(layout);
  buildVolume(layout);
  buildSurfaceCollision(layout);
  buildExport(layout);
  layout->addStretch(1);
  showParameters(shown_);
}

void StylePanel::showParameters(const StyleParameters& parameters)
{
  shown_ = parameters;
  for (const std::function<void()>& refresh : refresh_)
  {
    refresh();
  }
  // Fields the style ignores as it stands are greyed out (a fitted mapping's centre, ...).
  const auto enable = [this](const char* prefix, bool on)
  {
    for (QWidget* w : findChildren<QWidget*>(QRegularExpression(
           QStringLiteral("^%1").arg(QRegularExpression::escape(QString::fromLatin1(prefix))))))
    {
      w->setEnabled(on);
    }
  };
  const bool fitted = shown_.mapping.fitToSurface;
  enable("mapping.centre", !fitted);
  enable("mapping.height_range", !fitted && shown_.mapping.kind == hair::MappingKind::Cylindrical);
  enable("bounding_volume.fit_scale", shown_.volume.kind == hair::VolumeKind::Fitted);
  const bool explicitVolume = shown_.volume.kind == hair::VolumeKind::Explicit;
  enable("bounding_volume.centre", explicitVolume);
  enable("bounding_volume.radii", explicitVolume);
  enable("bounding_volume.axes", explicitVolume);
}

void StylePanel::setMessage(const QString& message)
{
  message_->setText(message);
  message_->setVisible(!message.isEmpty());
}

void StylePanel::change(const char* field, const std::function<void(StyleParameters&)>& edit)
{
  StyleParameters changed = shown_;
  edit(changed);
  setMessage({});
  emit edited(changed, QString::fromLatin1(field));
}

void StylePanel::addNumber(QFormLayout* form,
  const QString& label,
  const char* field,
  double low,
  double high,
  int decimals,
  const Read& read,
  Apply apply)
{
  QDoubleSpinBox* box = makeNumber(this, low, high, decimals);
  box->setObjectName(field);
  box->setToolTip(QString::fromLatin1(field));
  refresh_.emplace_back(
    [this, box, read]
    {
      const QSignalBlocker block(box);
      box->setValue(read(shown_));
    });
  connect(box,
    qOverload<double>(&QDoubleSpinBox::valueChanged),
    this,
    [this, field, apply](double v) { change(field, [&](StyleParameters& p) { apply(p, v); }); });
  form->addRow(label, box);
}

void StylePanel::addInteger(QFormLayout* form,
  const QString& label,
  const char* field,
  int low,
  int high,
  const Read& read,
  Apply apply)
{
  auto* box = new QSpinBox(this);
  keepWheelForScrolling(box);
  box->setRange(low, high);
  box->setKeyboardTracking(false);
  box->setObjectName(field);
  box->setToolTip(QString::fromLatin1(field));
  refresh_.emplace_back(
    [this, box, read]
    {
      const QSignalBlocker block(box);
      box->setValue(static_cast<int>(read(shown_)));
    });
  connect(box,
    qOverload<int>(&QSpinBox::valueChanged),
    this,
    [this, field, apply](int v)
    { change(field, [&](StyleParameters& p) { apply(p, static_cast<double>(v)); }); });
  form->addRow(label, box);
}

void StylePanel::addChoice(QFormLayout* form,
  const QString& label,
  const char* field,
  const QStringList& choices,
  const Read& read,
  Apply apply)
{
  auto* box = new QComboBox(this);
  keepWheelForScrolling(box);
  box->addItems(choices);
  box->setObjectName(field);
  box->setToolTip(QString::fromLatin1(field));
  refresh_.emplace_back(
    [this, box, read]
    {
      const QSignalBlocker block(box);
      box->setCurrentIndex(static_cast<int>(read(shown_)));
    });
  connect(box,
    qOverload<int>(&QComboBox::activated),
    this,
    [this, field, apply](int index)
    { change(field, [&](StyleParameters& p) { apply(p, static_cast<double>(index)); }); });
  form->addRow(label, box);
}

void StylePanel::addCheck(QFormLayout* form,
  const QString& label,
  const char* field,
  const Read& read,
  Apply apply)
{
  auto* box = new QCheckBox(this);
  box->setObjectName(field);
  box->setToolTip(QString::fromLatin1(field));
  refresh_.emplace_back(
    [this, box, read]
    {
      const QSignalBlocker block(box);
      box->setChecked(read(shown_) != 0.0);
    });
  connect(box,
    &QCheckBox::toggled,
    this,
    [this, field, apply](bool on)
    { change(field, [&](StyleParameters& p) { apply(p, on ? 1.0 : 0.0); }); });
  form->addRow(label, box);
}

void StylePanel::addVector(QFormLayout* form,
  const QString& label,
  const char* field,
  double low,
  double high,
  int decimals,
  std::function<glm::vec3(const StyleParameters&)> read,
  std::function<void(StyleParameters&, const glm::vec3&)> apply)
{
  auto* row = new QWidget(this);
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  for (int c = 0; c < 3; ++c)
  {
    QDoubleSpinBox* box = makeNumber(row, low, high, decimals);
    box->setObjectName(QString("%1.%2").arg(field).arg("xyz"[c]));
    box->setToolTip(QString("%1 %2").arg(field).arg("xyz"[c]));
    box->setButtonSymbols(QAbstractSpinBox::NoButtons);
    box->setMinimumWidth(44);
    layout->addWidget(box);
    refresh_.emplace_back(
      [this, box, read, c]
      {
        const QSignalBlocker block(box);
        box->setValue(static_cast<double>(read(shown_)[c]));
      });
    connect(box,
      qOverload<double>(&QDoubleSpinBox::valueChanged),
      this,
      [this, field, read, apply, c](double v)
      {
        change(field,
          [&](StyleParameters& p)
          {
            glm::vec3 value = read(p);
            value[c] = toFloat(v);
            apply(p, value);
          });
      });
  }
  form->addRow(label, row);
}

void StylePanel::addSeed(QFormLayout* form)
{
  // A 64-bit seed does not fit a spin box: a line edit that takes an unsigned integer.
  auto* edit = new QLineEdit(this);
  edit->setObjectName("growth.seed");
  edit->setToolTip("growth.seed");
  refresh_.emplace_back(
    [this, edit]
    {
      const QSignalBlocker block(edit);
      edit->setText(QString::number(static_cast<qulonglong>(shown_.growth.seed)));
    });
  connect(edit,
    &QLineEdit::editingFinished,
    this,
    [this, edit]
    {
      bool ok = false;
      const qulonglong seed = edit->text().trimmed().toULongLong(&ok);
      if (!ok)
      {
        setMessage(
          tr("growth.seed: \"%1\" is not a whole number from 0 to 2^64 - 1").arg(edit->text()));
        edit->setText(QString::number(static_cast<qulonglong>(shown_.growth.seed)));
        return;
      }
      if (seed != shown_.growth.seed)
      {
        change("growth.seed", [seed](StyleParameters& p) { p.growth.seed = seed; });
      }
    });
  form->addRow(tr("Seed"), edit);
}

void StylePanel::buildGrowth(QVBoxLayout* layout)
{
  auto* box = new QGroupBox(tr("Growth"), this);
  auto* form = new QFormLayout(box);
  addNumber(
    form,
    tr("Max length"),
    "growth.max_length",
    -kLarge,
    kLarge,
    3,
    [](const StyleParameters& p) { return static_cast<double>(p.growth.maxLength); },
    [](StyleParameters& p, double v) { p.growth.maxLength = toFloat(v); });
  addNumber(
    form,
    tr("Max density"),
    "growth.max_density",
    -kLarge,
    kLargeDensity,
    2,
    [](const StyleParameters& p) { return static_cast<double>(p.growth.maxDensity); },
    [](StyleParameters& p, double v) { p.growth.maxDensity = toFloat(v); });
  addChoice(
    form,
    tr("Density per"),
    "growth.density_mode",
    { tr("texel"), tr("unit area") },
    [](const StyleParameters& p)
    { return p.growth.densityMode == hair::DensityMode::PerTexel ? 0.0 : 1.0; },
    [](StyleParameters& p, double v) {
      p.growth.densityMode = v == 0.0 ? hair::DensityMode::PerTexel : hair::DensityMode::PerArea;
    });
  addNumber(
    form,
    tr("Max growth rate"),
    "growth.max_growth_rate",
    -kLarge,
    kLarge,
    3,
    [](const StyleParameters& p) { return static_cast<double>(p.growth.maxGrowthRate); },
    [](StyleParameters& p, double v) { p.growth.maxGrowthRate = toFloat(v); });
  addInteger(
    form,
    tr("Segments"),
    "growth.segments",
    0,
    10000,
    [](const StyleParameters& p) { return static_cast<double>(p.growth.segments); },
    [](StyleParameters& p, double v) { p.growth.segments = static_cast<int>(v); });
  addNumber(
    form,
    tr("Stiffness"),
    "growth.stiffness",
    -kLarge,
    kLarge,
    3,
    [](const StyleParameters& p) { return static_cast<double>(p.growth.stiffness); },
    [](StyleParameters& p, double v) { p.growth.stiffness = toFloat(v); });
  addChoice(
    form,
    tr("Bending"),
    "growth.bend_model",
    { tr("discrete"), tr("continuous") },
    [](const StyleParameters& p)
    { return p.growth.bendModel == hair::BendModel::Discrete ? 0.0 : 1.0; },
    [](StyleParameters& p, double v)
    { p.growth.bendModel = v == 0.0 ? hair::BendModel::Discrete : hair::BendModel::Continuous; });
  addNumber(
    form,
    tr("Gravity"),
    "growth.gravity",
    -kLarge,
    kLarge,
    3,
    [](const StyleParameters& p) { return static_cast<double>(p.growth.gravity); },
    [](StyleParameters& p, double v) { p.growth.gravity = toFloat(v); });
  addVector(
    form,
    tr("Gravity direction"),
    "growth.gravity_direction",
    -kLarge,
    kLarge,
    2,
    [](const StyleParameters& p) { return p.growth.gravityDirection; },
    [](StyleParameters& p, const glm::vec3& v) { p.growth.gravityDirection = v; });
  addNumber(
    form,
    tr("Direction jitter"),
    "growth.direction_jitter",
    -kLarge,
    kLarge,
    3,
    [](const StyleParameters& p) { return static_cast<double>(p.growth.directionJitter); },
    [](StyleParameters& p, double v) { p.growth.directionJitter = toFloat(v); });
  addNumber(
    form,
    tr("Length jitter"),
    "growth.length_jitter",
    -kLarge,
    kLarge,
    3,
    [](const StyleParameters& p) { return static_cast<double>(p.growth.lengthJitter); },
    [](StyleParameters& p, double v) { p.growth.lengthJitter = toFloat(v); });
  addNumber(
    form,
    tr("Colour jitter"),
    "growth.colour_jitter",
    -kLarge,
    kLarge,
    3,
    [](const StyleParameters& p) { return static_cast<double>(p.growth.colourJitter); },
    [](StyleParameters& p, double v) { p.growth.colourJitter = toFloat(v); });
  addNumber(
    form,
    tr("Comb scale"),
    "growth.comb_scale",
    -kLarge,
    kLarge,
    3,
    [](const StyleParameters& p) { return static_cast<double>(p.growth.combScale); },
    [](StyleParameters& p, double v) { p.growth.combScale = toFloat(v); });
  // The scales of the optional shape maps (issue 15); they act where the style has the map.
  addNumber(
    form,
    tr("Max stiffness (map)"),
    "growth.max_stiffness",
    1e-6,
    kLarge,
    3,
    [](const StyleParameters& p) { return static_cast<double>(p.growth.maxStiffness); },
    [](StyleParameters& p, double v) { p.growth.maxStiffness = toFloat(v); });
  addNumber(
    form,
    tr("Ageing time (map)"),
    "growth.ageing_time",
    1e-6,
    kLarge,
    3,
    [](const StyleParameters& p) { return static_cast<double>(p.growth.ageingTime); },
    [](StyleParameters& p, double v) { p.growth.ageingTime = toFloat(v); });
  addNumber(
    form,
    tr("Max width (map)"),
    "growth.max_width",
    0.0,
    kLarge,
    4,
    [](const StyleParameters& p) { return static_cast<double>(p.growth.maxWidth); },
    [](StyleParameters& p, double v) { p.growth.maxWidth = toFloat(v); });
  addNumber(
    form,
    tr("Curl radius (map)"),
    "growth.max_curl_radius",
    0.0,
    kLarge,
    4,
    [](const StyleParameters& p) { return static_cast<double>(p.growth.maxCurlRadius); },
    [](StyleParameters& p, double v) { p.growth.maxCurlRadius = toFloat(v); });
  addNumber(
    form,
    tr("Curl turns (map)"),
    "growth.max_curl_frequency",
    0.0,
    kLarge,
    3,
    [](const StyleParameters& p) { return static_cast<double>(p.growth.maxCurlFrequency); },
    [](StyleParameters& p, double v) { p.growth.maxCurlFrequency = toFloat(v); });
  addNumber(
    form,
    tr("Frizz (map)"),
    "growth.max_frizz",
    0.0,
    kLarge,
    4,
    [](const StyleParameters& p) { return static_cast<double>(p.growth.maxFrizz); },
    [](StyleParameters& p, double v) { p.growth.maxFrizz = toFloat(v); });
  addNumber(
    form,
    tr("Clump radius (map)"),
    "growth.max_clump_radius",
    0.0,
    kLarge,
    4,
    [](const StyleParameters& p) { return static_cast<double>(p.growth.maxClumpRadius); },
    [](StyleParameters& p, double v) { p.growth.maxClumpRadius = toFloat(v); });
  addSeed(form);
  layout->addWidget(box);
}

void StylePanel::buildMapping(QVBoxLayout* layout)
{
  auto* box = new QGroupBox(tr("Mapping"), this);
  auto* form = new QFormLayout(box);
  addChoice(
    form,
    tr("Kind"),
    "mapping.kind",
    { tr("cylindrical"), tr("spherical"), tr("uv"), tr("parametric") },
    [](const StyleParameters& p) { return static_cast<double>(p.mapping.kind); },
    [](StyleParameters& p, double v) { p.mapping.kind = static_cast<hair::MappingKind>(v); });
  addCheck(
    form,
    tr("Fit to surface"),
    "mapping.fit_to_surface",
    [](const StyleParameters& p) { return p.mapping.fitToSurface ? 1.0 : 0.0; },
    [](StyleParameters& p, double v) { p.mapping.fitToSurface = v != 0.0; });
  addVector(
    form,
    tr("Centre"),
    "mapping.centre",
    -kLarge,
    kLarge,
    3,
    [](const StyleParameters& p) { return p.mapping.centre; },
    [](StyleParameters& p, const glm::vec3& v) { p.mapping.centre = v; });
  addVector(
    form,
    tr("Axis"),
    "mapping.axis",
    -kLarge,
    kLarge,
    3,
    [](const StyleParameters& p) { return p.mapping.axis; },
    [](StyleParameters& p, const glm::vec3& v) { p.mapping.axis = v; });
  addVector(
    form,
    tr("Front"),
    "mapping.front",
    -kLarge,
    kLarge,
    3,
    [](const StyleParameters& p) { return p.mapping.front; },
    [](StyleParameters& p, const glm::vec3& v) { p.mapping.front = v; });
  addNumber(
    form,
    tr("Height min"),
    "mapping.height_range.min",
    -kLarge,
    kLarge,
    3,
    [](const StyleParameters& p) { return static_cast<double>(p.mapping.heightMin); },
    [](StyleParameters& p, double v) { p.mapping.heightMin = toFloat(v); });
  addNumber(
    form,
    tr("Height max"),
    "mapping.height_range.max",
    -kLarge,
    kLarge,
    3,
    [](const StyleParameters& p) { return static_cast<double>(p.mapping.heightMax); },
    [](StyleParameters& p, double v) { p.mapping.heightMax = toFloat(v); });
  layout->addWidget(box);
}

void StylePanel::buildAppearance(QVBoxLayout* layout)
{
  auto* box = new QGroupBox(tr("Appearance"), this);
  auto* form = new QFormLayout(box);
  addChoice(
    form,
    tr("Shading"),
    "appearance.shading",
    // Marschner: the view's lobes with the hair's shadow on itself, and the path tracer's fibre
    // (follicle-cli --renderer path).
    { tr("flat"), tr("kajiya-kay"), tr("marschner") },
    [](const StyleParameters& p) { return static_cast<double>(p.appearance.shading); },
    [](StyleParameters& p, double v)
    { p.appearance.shading = static_cast<hair::ShadingModel>(static_cast<int>(v)); });
  addNumber(
    form,
    tr("Root to tip"),
    "appearance.root_to_tip",
    -kLarge,
    kLarge,
    2,
    [](const StyleParameters& p) { return static_cast<double>(p.appearance.rootToTip); },
    [](StyleParameters& p, double v) { p.appearance.rootToTip = toFloat(v); });
  // The fibre (Marschner shading and the path tracer).
  addCheck(
    form,
    tr("Self-shadowing"),
    "appearance.shadows",
    [](const StyleParameters& p) { return p.appearance.shadows ? 1.0 : 0.0; },
    [](StyleParameters& p, double v) { p.appearance.shadows = v != 0.0; });
  addChoice(
    form,
    tr("Fibre colour"),
    "appearance.colour_source",
    { tr("colour map"), tr("melanin") },
    [](const StyleParameters& p) { return static_cast<double>(p.appearance.colourSource); },
    [](StyleParameters& p, double v)
    { p.appearance.colourSource = static_cast<hair::FibreColourSource>(static_cast<int>(v)); });
  addNumber(
    form,
    tr("Eumelanin"),
    "appearance.eumelanin",
    0.0,
    50.0,
    2,
    [](const StyleParameters& p) { return static_cast<double>(p.appearance.eumelanin); },
    [](StyleParameters& p, double v) { p.appearance.eumelanin = toFloat(v); });
  addNumber(
    form,
    tr("Pheomelanin"),
    "appearance.pheomelanin",
    0.0,
    50.0,
    2,
    [](const StyleParameters& p) { return static_cast<double>(p.appearance.pheomelanin); },
    [](StyleParameters& p, double v) { p.appearance.pheomelanin = toFloat(v); });
  addNumber(
    form,
    tr("Longitudinal roughness"),
    "appearance.longitudinal_roughness",
    0.01,
    1.0,
    2,
    [](const StyleParameters& p)
    { return static_cast<double>(p.appearance.longitudinalRoughness); },
    [](StyleParameters& p, double v) { p.appearance.longitudinalRoughness = toFloat(v); });
  addNumber(
    form,
    tr("Azimuthal roughness"),
    "appearance.azimuthal_roughness",
    0.01,
    1.0,
    2,
    [](const StyleParameters& p) { return static_cast<double>(p.appearance.azimuthalRoughness); },
    [](StyleParameters& p, double v) { p.appearance.azimuthalRoughness = toFloat(v); });
  addNumber(
    form,
    tr("Cuticle tilt (°)"),
    "appearance.cuticle_tilt",
    0.0,
    10.0,
    1,
    [](const StyleParameters& p) { return static_cast<double>(p.appearance.cuticleTilt); },
    [](StyleParameters& p, double v) { p.appearance.cuticleTilt = toFloat(v); });
  addNumber(
    form,
    tr("Refractive index"),
    "appearance.refractive_index",
    1.0,
    3.0,
    2,
    [](const StyleParameters& p) { return static_cast<double>(p.appearance.refractiveIndex); },
    [](StyleParameters& p, double v) { p.appearance.refractiveIndex = toFloat(v); });
  layout->addWidget(box);
}

void StylePanel::buildVolume(QVBoxLayout* layout)
{
  auto* box = new QGroupBox(tr("Bounding volume (collision)"), this);
  auto* form = new QFormLayout(box);
  addChoice(
    form,
    tr("Kind"),
    "bounding_volume.kind",
    { tr("none"), tr("fitted"), tr("ellipsoid") },
    [](const StyleParameters& p) { return static_cast<double>(p.volume.kind); },
    [](StyleParameters& p, double v) { p.volume.kind = static_cast<hair::VolumeKind>(v); });
  addNumber(
    form,
    tr("Fit scale"),
    "bounding_volume.fit_scale",
    -kLarge,
    kLarge,
    3,
    [](const StyleParameters& p) { return static_cast<double>(p.volume.fitScale); },
    [](StyleParameters& p, double v) { p.volume.fitScale = toFloat(v); });
  addVector(
    form,
    tr("Centre"),
    "bounding_volume.centre",
    -kLarge,
    kLarge,
    3,
    [](const StyleParameters& p) { return p.volume.volume.centre; },
    [](StyleParameters& p, const glm::vec3& v) { p.volume.volume.centre = v; });
  addVector(
    form,
    tr("Radii"),
    "bounding_volume.radii",
    -kLarge,
    kLarge,
    3,
    [](const StyleParameters& p) { return p.volume.volume.radii; },
    [](StyleParameters& p, const glm::vec3& v) { p.volume.volume.radii = v; });
  addVector(
    form,
    tr("Axes (X-Y-Z °)"),
    "bounding_volume.axes",
    -360.0,
    360.0,
    1,
    [](const StyleParameters& p) { return eulerDegrees(p.volume.volume.axes); },
    [](StyleParameters& p, const glm::vec3& v) { p.volume.volume.axes = axesFromEulerDegrees(v); });
  layout->addWidget(box);
}

void StylePanel::buildSurfaceCollision(QVBoxLayout* layout)
{
  auto* box = new QGroupBox(tr("Surface collision"), this);
  auto* form = new QFormLayout(box);
  addCheck(
    form,
    tr("Enabled"),
    "surface_collision.enabled",
    [](const StyleParameters& p) { return p.collision.enabled ? 1.0 : 0.0; },
    [](StyleParameters& p, double v) { p.collision.enabled = v != 0.0; });
  // Below 0: the default clearance, a fraction of the surface's bounding-box diagonal.
  addNumber(
    form,
    tr("Offset (< 0: default)"),
    "surface_collision.offset",
    -kLarge,
    kLarge,
    4,
    [](const StyleParameters& p) { return static_cast<double>(p.collision.offset); },
    [](StyleParameters& p, double v) { p.collision.offset = toFloat(v); });
  addNumber(
    form,
    tr("Min root angle (°)"),
    "surface_collision.min_root_angle",
    -kLarge,
    kLarge,
    1,
    [](const StyleParameters& p) { return static_cast<double>(p.collision.minRootAngle); },
    [](StyleParameters& p, double v) { p.collision.minRootAngle = toFloat(v); });
  layout->addWidget(box);
}

void StylePanel::buildExport(QVBoxLayout* layout)
{
  auto* box = new QGroupBox(tr("Export (strand files)"), this);
  auto* form = new QFormLayout(box);
  addChoice(
    form,
    tr("Model units"),
    "export.units",
    { tr("unit (no claim)"), tr("m"), tr("cm"), tr("mm") },
    [](const StyleParameters& p) { return static_cast<double>(p.exports.units); },
    [](StyleParameters& p, double v)
    { p.exports.units = static_cast<hair::LengthUnit>(static_cast<int>(v)); });
  addChoice(
    form,
    tr("Up axis"),
    "export.up",
    { tr("y"), tr("z") },
    [](const StyleParameters& p) { return static_cast<double>(p.exports.up); },
    [](StyleParameters& p, double v)
    { p.exports.up = static_cast<hair::UpAxis>(static_cast<int>(v)); });
  // 0: a share of the model's size (doc/STYLE_FORMAT.md).
  addNumber(
    form,
    tr("Root width (0: auto)"),
    "export.width",
    -kLarge,
    kLarge,
    5,
    [](const StyleParameters& p) { return static_cast<double>(p.exports.width); },
    [](StyleParameters& p, double v) { p.exports.width = toFloat(v); });
  addNumber(
    form,
    tr("Tip share"),
    "export.tip_share",
    -kLarge,
    kLarge,
    2,
    [](const StyleParameters& p) { return static_cast<double>(p.exports.tipShare); },
    [](StyleParameters& p, double v) { p.exports.tipShare = toFloat(v); });
  layout->addWidget(box);
}
} // namespace follicle::gui
