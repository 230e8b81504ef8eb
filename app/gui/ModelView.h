#pragma once
/**
 * @file ModelView.h
 * @brief The 3D view: the session's scene in a QVTKOpenGLNativeWidget, brush strokes from the
 * mouse, the brush circle, single-strand placement, frame timing.
 */
#include "SessionScene.h"
#include "StylingSession.h"

#include <QElapsedTimer>
#include <QVTKOpenGLNativeWidget.h>

#include "vtkHairBrushInteractorStyle.h"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <optional>

namespace follicle::gui
{
/// What the left mouse button does in the view.
enum class Tool
{
  Brush,   ///< paint with the session's brush
  Strand,  ///< click to place a single strand, or to select one (Delete removes it)
  Navigate ///< rotate the camera (as Alt + left drag does in the other tools)
};

/**
 * @class ModelView
 * @brief Shows a StylingSession and turns mouse strokes into stamps.
 *
 * Each mouse event of a stroke picks the surface (vtkHairBrushPicker) and stamps the brush
 * there, with sub-stamps every half radius when the cursor jumped; the stamp's time is the Qt
 * event's timestamp, so the comb's speed is the cursor's own. Only the chunks of regrown tiles
 * are rebuilt; while a stroke lasts on a large groom the view draws a quarter of the strands.
 * Renders are coalesced: many events, one frame.
 */
class ModelView : public QVTKOpenGLNativeWidget
{
  Q_OBJECT
public:
  explicit ModelView(QWidget* parent = nullptr);
  ~ModelView() override;

  /// The session to show (not owned); call sessionRebuilt() when its grower changes.
  void setSession(StylingSession* session);
  void sessionRebuilt();
  /// The groom changed everywhere (growth time, undo of a big edit...).
  void groomChanged();
  void tilesChanged(const std::vector<std::size_t>& tiles);
  void mapsChanged();

  void setTool(Tool tool);
  Tool tool() const { return tool_; }
  SessionScene* scene() const { return scene_.get(); }
  vtkRenderer* renderer() const { return renderer_; }

  /// The camera looking at the model's front (-X, as Follicle's head faces), framing it.
  void resetCamera();
  /// Renders at the next turn of the event loop (many requests, one frame).
  void requestRender();
  /// Renders now.
  void renderNow();

  /// Display pixel (origin bottom left) of a model point, and the widget position of a display
  /// pixel: what tests use to aim the mouse.
  QPointF widgetPositionOf(const glm::vec3& point) const;
  /// What a click at widget position @p position would hit.
  std::optional<SurfaceHit> pickAt(const QPointF& position) const;

  std::optional<std::size_t> selectedStrand() const { return selected_; }
  void deleteSelectedStrand();

  /// Draw the preview while painting when the groom has more strands than this.
  void setPreviewThreshold(std::size_t strands) { previewThreshold_ = strands; }

  double lastFrameMilliseconds() const { return lastFrameMs_; }
  double lastStampMilliseconds() const { return lastStampMs_; }

signals:
  /// A stroke or a strand placement ended with an edit to push on the undo stack.
  void editMade(const follicle::SessionEdit& edit);
  /// Strands changed during a stroke (for the status bar and the map previews).
  void strandsChanged();
  void frameRendered(double milliseconds);
  void selectionChanged();

protected:
  bool event(QEvent* event) override;

private:
  void onStrokeStart(int x, int y);
  void onStrokeMove(int x, int y);
  void onStrokeEnd();
  void onHover(int x, int y);
  void stampAt(const SurfaceHit& hit, double seconds);

  StylingSession* session_ = nullptr;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkHairBrushInteractorStyle> style_;
  std::unique_ptr<SessionScene> scene_;
  Tool tool_ = Tool::Brush;
  bool renderPending_ = false;
  double eventSeconds_ = 0.0;
  std::optional<SurfaceHit> lastHit_;
  double lastHitSeconds_ = 0.0;
  std::optional<std::size_t> selected_;
  std::size_t previewThreshold_ = 40000;
  QElapsedTimer frameTimer_;
  double lastFrameMs_ = 0.0;
  double lastStampMs_ = 0.0;
};
} // namespace follicle::gui
