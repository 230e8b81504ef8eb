#pragma once
/**
 * @file StylePanel.h
 * @brief The Style dock: every growth, mapping, appearance, bounding-volume and export field of
 * doc/STYLE_FORMAT.md as a control. A change is checked by the format's own rules and handed to
 * the window as the whole new set of parameters, which makes it one undoable edit and regrows
 * what it affects.
 */
#include "StyleParameters.h"

#include <QWidget>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <functional>
#include <vector>

class QFormLayout;
class QLabel;
class QVBoxLayout;

namespace follicle::gui
{
/**
 * @class StylePanel
 * @brief Shows a style's parameters and emits edited() for each change a user makes.
 *
 * Controls carry the field's name from doc/STYLE_FORMAT.md as their object name
 * ("growth.max_length"); spin boxes report a value when it is entered (Return, focus out, an
 * arrow step), not per keystroke.
 */
class StylePanel : public QWidget
{
  Q_OBJECT
public:
  explicit StylePanel(QWidget* parent = nullptr);

  /// Shows @p parameters (no signal).
  void showParameters(const StyleParameters& parameters);
  const StyleParameters& parameters() const { return shown_; }
  /// A message under the controls (a refused value), empty to clear.
  void setMessage(const QString& message);

signals:
  /// The user changed @p field ("growth.max_length"); @p parameters are all of them, changed.
  void edited(const follicle::StyleParameters& parameters, const QString& field);

private:
  using Apply = std::function<void(StyleParameters&, double)>;
  using Read = std::function<double(const StyleParameters&)>;

  void buildGrowth(QVBoxLayout* layout);
  void buildMapping(QVBoxLayout* layout);
  void buildAppearance(QVBoxLayout* layout);
  void buildVolume(QVBoxLayout* layout);
  void buildSurfaceCollision(QVBoxLayout* layout);
  void buildExport(QVBoxLayout* layout);

  void addNumber(QFormLayout* form,
    const QString& label,
    const char* field,
    double low,
    double high,
    int decimals,
    const Read& read,
    Apply apply);
  void addInteger(QFormLayout* form,
    const QString& label,
    const char* field,
    int low,
    int high,
    const Read& read,
    Apply apply);
  void addChoice(QFormLayout* form,
    const QString& label,
    const char* field,
    const QStringList& choices,
    const Read& read,
    Apply apply);
  void addCheck(QFormLayout* form,
    const QString& label,
    const char* field,
    const Read& read,
    Apply apply);
  /// A vector as three numbers in a row.
  void addVector(QFormLayout* form,
    const QString& label,
    const char* field,
    double low,
    double high,
    int decimals,
    std::function<glm::vec3(const StyleParameters&)> read,
    std::function<void(StyleParameters&, const glm::vec3&)> apply);
  void addSeed(QFormLayout* form);
  void change(const char* field, const std::function<void(StyleParameters&)>& edit);

  StyleParameters shown_;
  std::vector<std::function<void()>> refresh_; ///< each control's "show shown_"
  QLabel* message_ = nullptr;
};

/// The rotation of @p axes (orthonormal columns) as X-Y-Z Euler angles in degrees, and back.
glm::vec3 eulerDegrees(const glm::mat3& axes);
glm::mat3 axesFromEulerDegrees(const glm::vec3& degrees);
} // namespace follicle::gui
