#include "ModelView.h"

#include "vtkHairBrushInteractorStyle.h"
#include "vtkHairTiledStrands.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QTimer>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <glm/geometric.hpp>

#include <chrono>
#include <cmath>
#include <functional>
#include <ostream>

namespace follicle::gui
{
namespace
{
/// Calls @p callback with the event's call data whenever @p object invokes @p event (VTK 9.1's
/// AddObserver takes no lambdas). The command lives as long as the object holds it.
void observe(vtkObject* object, unsigned long event, std::function<void(void*)> callback)
{
  auto command = vtkSmartPointer<vtkCallbackCommand>::New();
  auto* holder = new std::function<void(void*)>(std::move(callback));
  command->SetClientData(holder);
  command->SetCallback([](vtkObject*, unsigned long, void* client, void* callData)
    { (*static_cast<std::function<void(void*)>*>(client))(callData); });
  command->SetClientDataDeleteCallback(
    [](void* client) { delete static_cast<std::function<void(void*)>*>(client); });
  object->AddObserver(event, command);
}

double nowMs()
{
  return std::chrono::duration<double, std::milli>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

/// The wheel is quiet this long before the full groom is drawn again.
constexpr int kWheelIdleMs = 250;
} // namespace

glm::vec3 brushLook(hair::BrushKind kind, const glm::vec3& colour)
{
  switch (kind)
  {
    case hair::BrushKind::Placement:
      return { 0.35f, 0.95f, 0.35f };
    case hair::BrushKind::Colour:
      // The colour it paints, lifted a little so that a dark brown still shows on the skin.
      return glm::mix(colour, glm::vec3(1.0f), 0.25f);
    case hair::BrushKind::Comb:
      return { 0.3f, 0.75f, 1.0f };
    case hair::BrushKind::Eraser:
      return { 1.0f, 0.3f, 0.3f };
    case hair::BrushKind::Smooth:
      return { 0.75f, 0.55f, 1.0f };
    case hair::BrushKind::Puff:
      return { 1.0f, 0.6f, 0.85f };
    case hair::BrushKind::Cut:
      return { 1.0f, 0.6f, 0.2f };
    case hair::BrushKind::Length:
      return { 0.95f, 0.95f, 0.45f };
    case hair::BrushKind::Curl:
      return { 0.4f, 1.0f, 0.85f };
    case hair::BrushKind::Clump:
      return { 0.55f, 0.85f, 0.4f };
    case hair::BrushKind::Stiffness:
      return { 0.7f, 0.7f, 0.75f };
    case hair::BrushKind::Thickness:
      return { 0.85f, 0.7f, 0.5f };
    case hair::BrushKind::Ageing:
      return { 0.95f, 0.95f, 0.95f };
  }
  return { 1.0f, 0.85f, 0.2f };
}

ModelView::ModelView(QWidget* parent)
  : QVTKOpenGLNativeWidget(parent)
  , window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New())
  , renderer_(vtkSmartPointer<vtkRenderer>::New())
  , style_(vtkSmartPointer<vtkHairBrushInteractorStyle>::New())
  , wheelIdle_(new QTimer(this))
{
  setRenderWindow(window_);
  window_->AddRenderer(renderer_);
  window_->SetMultiSamples(0);
  renderer_->SetBackground(0.1, 0.1, 0.12);
  renderer_->SetBackground2(0.22, 0.22, 0.26);
  renderer_->GradientBackgroundOn();
  scene_ = std::make_unique<SessionScene>(renderer_);
  sampler_ =
    std::make_unique<StrokeSampler>([this](double x, double y) { return scene_->pick(x, y); });
  window_->GetInteractor()->SetInteractorStyle(style_);
  style_->SetDefaultRenderer(renderer_);

  observe(style_,
    vtkHairBrushInteractorStyle::StrokeStartEvent,
    [this](void* callData)
    {
      const int* p = static_cast<int*>(callData);
      onStrokeStart(p[0], p[1]);
    });
  observe(style_,
    vtkHairBrushInteractorStyle::StrokeMoveEvent,
    [this](void* callData)
    {
      const int* p = static_cast<int*>(callData);
      onStrokeMove(p[0], p[1]);
    });
  observe(style_, vtkHairBrushInteractorStyle::StrokeEndEvent, [this](void*) { onStrokeEnd(); });
  observe(style_,
    vtkHairBrushInteractorStyle::HoverEvent,
    [this](void* callData)
    {
      const int* p = static_cast<int*>(callData);
      onHover(p[0], p[1]);
    });
  // The camera's drags (rotate, pan, dolly): the preview while they last, then the full groom.
  observe(style_,
    vtkCommand::StartInteractionEvent,
    [this](void*)
    {
      cameraMoving_ = true;
      trace("camera-start");
      updatePreview();
    });
  observe(style_, vtkCommand::InteractionEvent, [this](void*) { followCursor(); });
  observe(style_,
    vtkCommand::EndInteractionEvent,
    [this](void*)
    {
      cameraMoving_ = false;
      trace("camera-end");
      updatePreview();
      followCursor();
      requestRender();
    });
  // A render answers the input that asked for it: its latency runs from that input.
  observe(renderer_,
    vtkCommand::StartEvent,
    [this](void*)
    {
      frameHasPreview_ = scene_->strands()->GetPreview();
      rendered_ = true;
      ++renders_;
      trace("render-start", frameHasPreview_ ? 1.0 : 0.0);
      if (input_)
      {
        timing_.input(input_->first, input_->second);
        input_.reset();
      }
    });
  observe(renderer_, vtkCommand::EndEvent, [this](void*) { trace("render-end"); });
  connect(this, &QOpenGLWidget::frameSwapped, this, &ModelView::onFrameSwapped);

  wheelIdle_->setSingleShot(true);
  wheelIdle_->setInterval(kWheelIdleMs);
  connect(wheelIdle_,
    &QTimer::timeout,
    this,
    [this]
    {
      wheelTurning_ = false;
      trace("wheel-end");
      updatePreview();
      requestRender();
    });
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setDefaultCursor(Qt::CrossCursor);
}

ModelView::~ModelView()
{
  scene_.reset();
}

void ModelView::setSession(StylingSession* session)
{
  session_ = session;
}

void ModelView::sessionRebuilt(bool resetCamera)
{
  if (!session_ || !session_->ready())
  {
    return;
  }
  scene_->rebuild(*session_);
  select(std::nullopt);
  if (resetCamera)
  {
    this->resetCamera();
  }
  brushChanged();
  requestRender();
}

void ModelView::groomChanged()
{
  scene_->groomChanged();
  if (selected_ && session_)
  {
    select(selected_);
  }
  requestRender();
}

void ModelView::poseChanged()
{
  if (!session_ || !session_->ready())
  {
    return;
  }
  scene_->poseChanged(*session_);
  if (selected_)
  {
    select(selected_);
  }
  followCursor();
}

void ModelView::tilesChanged(const std::vector<std::size_t>& tiles)
{
  scene_->tilesChanged(tiles);
  if (selected_ && session_)
  {
    select(selected_); // the strand may have moved, or gone (an undone placement)
  }
  requestRender();
}

void ModelView::mapsChanged()
{
  if (session_)
  {
    scene_->mapsChanged(*session_);
  }
  requestRender();
}

void ModelView::setTool(Tool tool)
{
  tool_ = tool;
  style_->SetPaintingEnabled(tool != Tool::Navigate);
  if (tool != Tool::Brush)
  {
    scene_->hideBrush();
  }
  switch (tool)
  {
    case Tool::Brush:
      setDefaultCursor(Qt::CrossCursor);
      break;
    case Tool::Strand:
      setDefaultCursor(Qt::PointingHandCursor);
      break;
    case Tool::Navigate:
      setDefaultCursor(Qt::OpenHandCursor);
      break;
  }
  brushChanged();
  followCursor();
  requestRender();
}

void ModelView::setBrushSize(const BrushSize& size)
{
  brushSize_ = size;
  followCursor();
}

float ModelView::radiusAt(const SurfaceHit& hit) const
{
  if (brushSize_.mode == BrushSize::Mode::Screen)
  {
    return static_cast<float>(brushSize_.pixels * scene_->worldPerPixel(hit.position));
  }
  return session_ ? session_->brushSettings().radius : 1.0f;
}

void ModelView::brushChanged()
{
  if (session_)
  {
    const hair::BrushSettings& s = session_->brushSettings();
    scene_->setBrushColour(brushLook(s.kind, s.colour));
  }
  followCursor();
}

void ModelView::resetCamera()
{
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(-1.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  renderer_->ResetCamera();
  renderer_->ResetCameraClippingRange();
  followCursor(); // the brush stays under the cursor, not where the old view put it
}

void ModelView::requestRender()
{
  requestedAfter_ = renders_;
  if (renderPending_)
  {
    return;
  }
  renderPending_ = true;
  QTimer::singleShot(0,
    this,
    [this]
    {
      // Someone rendered since the last request (vtkInteractorStyle renders the still frame
      // itself when a camera drag ends): that frame already shows it. Rendering again cost a
      // second full frame, half a second at 100k strands, before the release showed.
      if (renders_ != requestedAfter_)
      {
        renderPending_ = false;
        return;
      }
      renderNow();
    });
}

void ModelView::renderNow()
{
  renderPending_ = false;
  renderer_->ResetCameraClippingRange();
  window_->Render();
}

bool ModelView::largeGroom() const
{
  return session_ && session_->ready() && session_->groom().strandCount() > previewThreshold_;
}

void ModelView::updatePreview()
{
  const bool preview =
    largeGroom() && (cameraMoving_ || wheelTurning_ || (session_ && session_->inStroke()));
  scene_->setPreview(preview);
}

bool ModelView::event(QEvent* event)
{
  switch (event->type())
  {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseMove:
    {
      auto* mouse = static_cast<QMouseEvent*>(event);
      // VTK's events carry no time; the comb's speed needs the cursor's own.
      eventSeconds_ = static_cast<double>(mouse->timestamp()) / 1000.0;
      cursor_ = mouse->localPos();
      if (!input_)
      {
        input_ = { mouse->timestamp(), nowMs() }; // the earliest input the next frame answers
      }
      break;
    }
    case QEvent::Leave:
      cursor_.reset();
      if (tool_ == Tool::Brush && !style_->IsPainting())
      {
        scene_->hideBrush();
        requestRender();
      }
      break;
    case QEvent::Wheel:
    {
      // Coalesced: every click that arrived while a frame was drawn makes one zoom, one frame.
      auto* wheel = static_cast<QWheelEvent*>(event);
      if (!input_)
      {
        input_ = { wheel->timestamp(), nowMs() };
      }
      pendingWheel_ += static_cast<double>(wheel->angleDelta().y()) / 120.0;
      if (!wheelScheduled_)
      {
        wheelScheduled_ = true;
        QTimer::singleShot(0, this, [this] { applyWheel(); });
      }
      event->accept();
      return true;
    }
    case QEvent::KeyPress:
    {
      auto* key = static_cast<QKeyEvent*>(event);
      if ((key->key() == Qt::Key_Delete || key->key() == Qt::Key_Backspace) && selected_)
      {
        deleteSelectedStrand();
        return true;
      }
      break;
    }
    default:
      break;
  }
  const bool handled = QVTKOpenGLNativeWidget::event(event);
  if (input_ && !renderPending_)
  {
    input_.reset(); // an input that asked for no frame (a hover in the navigate tool)
  }
  return handled;
}

void ModelView::applyWheel()
{
  wheelScheduled_ = false;
  const double steps = pendingWheel_;
  pendingWheel_ = 0.0;
  if (steps == 0.0)
  {
    return;
  }
  trace("wheel", steps);
  wheelTurning_ = true;
  updatePreview();
  wheelIdle_->start();
  // As vtkInteractorStyleTrackballCamera zooms for one notch, to the power of the notches.
  const double factor =
    std::pow(1.1, 0.2 * style_->GetMotionFactor() * style_->GetMouseWheelMotionFactor() * steps);
  vtkCamera* camera = renderer_->GetActiveCamera();
  if (camera->GetParallelProjection())
  {
    camera->SetParallelScale(camera->GetParallelScale() / factor);
  }
  else
  {
    camera->Dolly(factor);
  }
  renderer_->ResetCameraClippingRange();
  followCursor();
  renderNow();
}

void ModelView::onStrokeStart(int x, int y)
{
  if (!session_ || !session_->ready())
  {
    return;
  }
  const std::optional<SurfaceHit> hit = scene_->pick(x, y);
  if (tool_ == Tool::Strand)
  {
    if (!hit)
    {
      return;
    }
    // Near an existing strand's root: select it; elsewhere: place a new one.
    const float reach = 0.5f * radiusAt(*hit);
    if (auto near = session_->nearestSingleStrand(*hit, reach))
    {
      select(near);
      emit selectionChanged();
      requestRender();
      return;
    }
    SessionEdit edit = session_->addSingleStrand(*hit);
    tilesChanged({ session_->groom().singleStrandTileIndex() });
    select(session_->style().singleStrands.size() - 1);
    emit selectionChanged();
    emit strandsChanged();
    emit editMade(edit);
    return;
  }
  // The radius of a screen-space brush is fixed at the press, where it presses.
  if (brushSize_.mode == BrushSize::Mode::Screen && hit)
  {
    session_->brushSettings().radius = radiusAt(*hit);
  }
  const float radius = session_->brushSettings().radius;
  const StrokeStart start = session_->beginStroke();
  if (start.regrewAll)
  {
    groomChanged();
  }
  if (!start.message.empty())
  {
    emit statusMessage(QString::fromStdString(start.message));
  }
  trace("stroke-start");
  updatePreview();
  applyStamps(sampler_->begin(
    x, y, eventSeconds_, radius, session_->brushSettings().kind == hair::BrushKind::Comb));
  if (hit)
  {
    showBrushAt(*hit, radius);
  }
  requestRender();
}

void ModelView::onStrokeMove(int x, int y)
{
  if (!session_ || !session_->inStroke())
  {
    return;
  }
  applyStamps(sampler_->moveTo(x, y, eventSeconds_));
  if (const std::optional<SurfaceHit> hit = scene_->pick(x, y))
  {
    showBrushAt(*hit, session_->brushSettings().radius);
  }
  else
  {
    scene_->hideBrush();
  }
  requestRender();
}

void ModelView::applyStamps(const std::vector<StrokeStamp>& stamps)
{
  if (stamps.empty())
  {
    return;
  }
  const double started = nowMs();
  const StampResult result = session_->stamps(stamps);
  if (!result.tiles.empty())
  {
    scene_->tilesChanged(result.tiles);
    // The chunks' polylines now, rather than in the render: the stamp's whole cost.
    scene_->strands()->UpdateChunks();
    lastStampMs_ = nowMs() - started;
    trace("stamps", static_cast<double>(stamps.size()));
    emit strandsChanged();
  }
}

void ModelView::showBrushAt(const SurfaceHit& hit, float radius)
{
  std::optional<SurfaceHit> image;
  if (const std::optional<MirrorPlane> plane = session_->mirrorPlane(session_->mirror()))
  {
    // The mirror is the rest pose's (as the stamps' are): its image, shown where the frame
    // has it.
    image = session_->mirrored(session_->restHit(hit), *plane, radius);
    if (image)
    {
      image = session_->shownHit(*image);
    }
  }
  scene_->showBrush(hit, radius, image);
}

void ModelView::onStrokeEnd()
{
  if (!session_ || !session_->inStroke())
  {
    return;
  }
  applyStamps(sampler_->end());
  SessionEdit edit = session_->endStroke();
  trace("stroke-end");
  updatePreview();
  requestRender();
  if (!edit.empty())
  {
    emit editMade(edit);
  }
}

void ModelView::onHover(int x, int y)
{
  if (!session_ || !session_->ready() || tool_ != Tool::Brush)
  {
    return;
  }
  if (const std::optional<SurfaceHit> hit = scene_->pick(x, y))
  {
    showBrushAt(*hit, radiusAt(*hit));
  }
  else
  {
    scene_->hideBrush();
  }
  requestRender();
}

void ModelView::followCursor()
{
  if (!session_ || !session_->ready() || tool_ != Tool::Brush || style_->IsPainting())
  {
    return;
  }
  if (!cursor_)
  {
    scene_->hideBrush();
    return;
  }
  if (const std::optional<SurfaceHit> hit = pickAt(*cursor_))
  {
    showBrushAt(*hit, radiusAt(*hit));
  }
  else
  {
    scene_->hideBrush();
  }
}

void ModelView::select(std::optional<std::size_t> strand)
{
  if (strand && session_ && *strand >= session_->style().singleStrands.size())
  {
    strand.reset();
  }
  selected_ = strand;
  if (session_)
  {
    scene_->setHighlightedStrand(*session_, selected_);
  }
}

void ModelView::deleteSelectedStrand()
{
  if (!session_ || !selected_)
  {
    return;
  }
  SessionEdit edit = session_->removeSingleStrand(*selected_);
  select(std::nullopt);
  tilesChanged({ session_->groom().singleStrandTileIndex() });
  emit selectionChanged();
  emit strandsChanged();
  if (!edit.empty())
  {
    emit editMade(edit);
  }
}

void ModelView::onFrameSwapped()
{
  // The window composes (and swaps) whenever any of its widgets repaints, the status bar's
  // numbers included: only a swap after a render of the scene is a new frame. Counting every
  // swap fed back (a new fps figure repainted the status bar, which swapped again) and kept
  // the window composing in a loop while the frame rate read in the hundreds.
  if (!rendered_)
  {
    return;
  }
  rendered_ = false;
  const double now = nowMs();
  const std::optional<double> latency = timing_.frameShown(now);
  if (frameHasPreview_)
  {
    ++previewFrames_;
  }
  if (trace_)
  {
    *trace_ << "frame," << now << ',' << (latency ? *latency : -1.0) << ','
            << (frameHasPreview_ ? 1 : 0) << ',' << scene_->strands()->GetShownPoints() << '\n';
  }
  emit frameShown();
}

void ModelView::trace(const char* what, double value)
{
  if (trace_)
  {
    *trace_ << what << ',' << nowMs() << ',' << value << '\n';
  }
}

std::optional<SurfaceHit> ModelView::pickAt(const QPointF& position) const
{
  // As QVTKInteractorAdapter converts: device pixels, y up from the bottom row.
  const double ratio = devicePixelRatioF();
  const double x = position.x() * ratio;
  const double y = height() * ratio - position.y() * ratio - 1.0;
  return scene_->pick(x, y);
}

QPointF ModelView::widgetPositionOf(const glm::vec3& point) const
{
  renderer_->SetWorldPoint(point.x, point.y, point.z, 1.0);
  renderer_->WorldToDisplay();
  double display[3];
  renderer_->GetDisplayPoint(display);
  const double ratio = devicePixelRatioF();
  const double heightPixels = height() * ratio;
  return { display[0] / ratio, (heightPixels - 1.0 - display[1]) / ratio };
}
} // namespace follicle::gui
