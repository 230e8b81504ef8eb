#pragma once
/**
 * @file ModelView.h
 * @brief The 3D view: the session's scene in a QVTKOpenGLNativeWidget, brush strokes from the
 * mouse (spaced along their path), the brush circle, single-strand placement, a camera that
 * draws the preview while it moves, and the time from input to screen.
 */
#include "FrameTiming.h"
#include "SessionScene.h"
#include "StrokeSampler.h"
#include "StylingSession.h"

#include <QVTKOpenGLNativeWidget.h>

#include "vtkHairBrushInteractorStyle.h"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <iosfwd>
#include <memory>
#include <optional>

class QTimer;

namespace follicle::gui
{
/// What the left mouse button does in the view.
enum class Tool
{
  Brush,   ///< paint with the session's brush
  Strand,  ///< click to place a single strand, or to select one (Delete removes it)
  Navigate ///< rotate the camera (as Alt + left drag does in the other tools)
};

/// How the brush's radius is given: relative to the model's size, or in screen pixels.
struct BrushSize
{
  enum class Mode
  {
    Model, ///< a fraction of the surface's bounding-box diagonal (the default)
    Screen ///< pixels on screen, whatever the zoom: the object radius is taken at each press
  };
  Mode mode = Mode::Model;
  double fraction = 0.033; ///< Model: radius / bounding-box diagonal (0.8 on the default head)
  double pixels = 40.0;    ///< Screen: radius in pixels
};

/// The look of the brush cursor for each brush (the circle's colour).
glm::vec3 brushLook(hair::BrushKind kind, const glm::vec3& colour);

/**
 * @class ModelView
 * @brief Shows a StylingSession and turns mouse strokes into stamps.
 *
 * A stroke's events go through a StrokeSampler: the cursor's path between two events is picked
 * onto the surface and stamped every quarter radius, with the stroke's direction and its speed
 * over the path; each event's stamps are regrown at once and drawn in one frame. The time of an
 * event is the Qt event's timestamp, so the comb's speed is the cursor's own. Only the chunks
 * of regrown tiles are rebuilt. On a large groom the view draws the preview (every n-th strand)
 * while a stroke lasts, while the camera moves and while the wheel turns, and the full groom
 * once they end. Wheel clicks are coalesced: all that arrived while a frame was drawn make one
 * zoom and one frame. Renders are coalesced too: many events, one frame.
 */
class ModelView : public QVTKOpenGLNativeWidget
{
  Q_OBJECT
public:
  explicit ModelView(QWidget* parent = nullptr);
  ~ModelView() override;

  /// The session to show (not owned); call sessionRebuilt() when its grower changes.
  void setSession(StylingSession* session);
  /// The session's grower changed: rebuild the scene (and frame the camera when @p resetCamera).
  void sessionRebuilt(bool resetCamera = true);
  /// The groom changed everywhere (growth time, undo of a big edit...).
  void groomChanged();
  /// The session was posed on another frame (or the rest pose) and regrown: the surface shows
  /// the pose, the strands are relaid, the brush follows the cursor onto the posed surface.
  void poseChanged();
  void tilesChanged(const std::vector<std::size_t>& tiles);
  void mapsChanged();

  void setTool(Tool tool);
  Tool tool() const { return tool_; }
  /// The brush's size (model-relative or on screen) and look.
  void setBrushSize(const BrushSize& size);
  const BrushSize& brushSize() const { return brushSize_; }
  /// The object-space radius a stroke at @p hit would paint with.
  float radiusAt(const SurfaceHit& hit) const;
  /// The brush circle's look follows the session's brush (call after its settings change).
  void brushChanged();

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

  /// Draw the preview while painting and moving the camera when the groom has more strands.
  void setPreviewThreshold(std::size_t strands) { previewThreshold_ = strands; }

  /// The work of the last event's stamps: pick, stamp, regrow and chunk rebuild (ms).
  double lastStampMilliseconds() const { return lastStampMs_; }
  /// Input to screen and frame rate, as the window system shows the frames.
  const FrameTiming& timing() const { return timing_; }
  /// Frames on screen since construction, and how many of them showed the preview.
  std::uint64_t framesShown() const { return timing_.frames(); }
  std::uint64_t previewFramesShown() const { return previewFrames_; }
  /// Writes a line per frame shown and per input to @p trace (null: none).
  void setTrace(std::ostream* trace) { trace_ = trace; }

signals:
  /// A stroke or a strand placement ended with an edit to push on the undo stack.
  void editMade(const follicle::SessionEdit& edit);
  /// Strands changed during a stroke (for the status bar and the map previews).
  void strandsChanged();
  /// A frame reached the screen (after the window swapped its buffers).
  void frameShown();
  void selectionChanged();
  /// A note for the status bar (a brush's map created, or why it could not be).
  void statusMessage(const QString& message);

protected:
  bool event(QEvent* event) override;

private:
  void onStrokeStart(int x, int y);
  void onStrokeMove(int x, int y);
  void onStrokeEnd();
  void onHover(int x, int y);
  void applyStamps(const std::vector<StrokeStamp>& stamps);
  void showBrushAt(const SurfaceHit& hit, float radius);
  /// Moves the brush circle to what is under the cursor now (after the camera moved).
  void followCursor();
  bool largeGroom() const;
  /// The preview while a stroke, a camera motion or the wheel lasts; the full groom after.
  void updatePreview();
  void applyWheel();
  void select(std::optional<std::size_t> strand);
  void onFrameSwapped();
  void trace(const char* what, double value = 0.0);

  StylingSession* session_ = nullptr;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkHairBrushInteractorStyle> style_;
  std::unique_ptr<SessionScene> scene_;
  std::unique_ptr<StrokeSampler> sampler_;
  Tool tool_ = Tool::Brush;
  BrushSize brushSize_;
  bool renderPending_ = false;
  std::uint64_t renders_ = 0;        ///< scene renders so far
  std::uint64_t requestedAfter_ = 0; ///< renders_ when the last render was requested
  double eventSeconds_ = 0.0;
  std::optional<std::size_t> selected_;
  std::size_t previewThreshold_ = 40000;
  double lastStampMs_ = 0.0;
  // The camera: moving (a drag), or turned by the wheel a moment ago.
  bool cameraMoving_ = false;
  bool wheelTurning_ = false;
  double pendingWheel_ = 0.0; ///< wheel steps (1 = one notch) not yet applied
  bool wheelScheduled_ = false;
  QTimer* wheelIdle_ = nullptr;
  std::optional<QPointF> cursor_; ///< the cursor in the widget, while it is over it
  // Input to screen.
  FrameTiming timing_;
  std::optional<std::pair<std::uint64_t, double>> input_; ///< event time, arrival, not yet drawn
  bool frameHasPreview_ = false;
  bool rendered_ = false; ///< the scene was rendered since the last swap
  std::uint64_t previewFrames_ = 0;
  std::ostream* trace_ = nullptr;
};
} // namespace follicle::gui
