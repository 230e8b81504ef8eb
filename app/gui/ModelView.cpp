#include "ModelView.h"

#include "vtkHairBrushInteractorStyle.h"
#include "vtkHairTiledStrands.h"

#include <QMouseEvent>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <glm/geometric.hpp>

#include <QTimer>

#include <chrono>
#include <cmath>
#include <functional>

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
} // namespace

ModelView::ModelView(QWidget* parent)
  : QVTKOpenGLNativeWidget(parent)
  , window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New())
  , renderer_(vtkSmartPointer<vtkRenderer>::New())
  , style_(vtkSmartPointer<vtkHairBrushInteractorStyle>::New())
{
  setRenderWindow(window_);
  window_->AddRenderer(renderer_);
  window_->SetMultiSamples(0);
  renderer_->SetBackground(0.1, 0.1, 0.12);
  renderer_->SetBackground2(0.22, 0.22, 0.26);
  renderer_->GradientBackgroundOn();
  scene_ = std::make_unique<SessionScene>(renderer_);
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
  auto start = std::make_shared<double>(0.0);
  observe(renderer_, vtkCommand::StartEvent, [start](void*) { *start = nowMs(); });
  observe(renderer_,
    vtkCommand::EndEvent,
    [this, start](void*)
    {
      lastFrameMs_ = nowMs() - *start;
      emit frameRendered(lastFrameMs_);
    });
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
}

ModelView::~ModelView()
{
  scene_.reset();
}

void ModelView::setSession(StylingSession* session)
{
  session_ = session;
}

void ModelView::sessionRebuilt()
{
  if (!session_ || !session_->ready())
  {
    return;
  }
  scene_->rebuild(*session_);
  selected_.reset();
  resetCamera();
  requestRender();
}

void ModelView::groomChanged()
{
  scene_->groomChanged();
  requestRender();
}

void ModelView::tilesChanged(const std::vector<std::size_t>& tiles)
{
  scene_->tilesChanged(tiles);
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
  requestRender();
}

void ModelView::resetCamera()
{
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(-1.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  renderer_->ResetCamera();
  renderer_->ResetCameraClippingRange();
}

void ModelView::requestRender()
{
  if (renderPending_)
  {
    return;
  }
  renderPending_ = true;
  QTimer::singleShot(0, this, [this] { renderNow(); });
}

void ModelView::renderNow()
{
  renderPending_ = false;
  renderer_->ResetCameraClippingRange();
  window_->Render();
}

bool ModelView::event(QEvent* event)
{
  switch (event->type())
  {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseMove:
      // VTK's events carry no time; the comb's speed needs the cursor's own.
      eventSeconds_ = static_cast<double>(static_cast<QMouseEvent*>(event)->timestamp()) / 1000.0;
      break;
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
  return QVTKOpenGLNativeWidget::event(event);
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
    const float reach = 0.5f * session_->brushSettings().radius;
    if (auto near = session_->nearestSingleStrand(hit->position, reach))
    {
      selected_ = near;
      emit selectionChanged();
      return;
    }
    SessionEdit edit = session_->addSingleStrand(*hit);
    selected_ = session_->style().singleStrands.size() - 1;
    tilesChanged({ session_->groom().singleStrandTileIndex() });
    emit selectionChanged();
    emit strandsChanged();
    emit editMade(edit);
    return;
  }
  session_->beginStroke();
  if (session_->groom().strandCount() > previewThreshold_)
  {
    scene_->setPreview(true);
  }
  lastHit_.reset();
  if (hit)
  {
    stampAt(*hit, eventSeconds_);
  }
}

void ModelView::onStrokeMove(int x, int y)
{
  if (!session_ || !session_->inStroke())
  {
    return;
  }
  const std::optional<SurfaceHit> hit = scene_->pick(x, y);
  if (!hit)
  {
    scene_->hideBrush();
    requestRender();
    return;
  }
  stampAt(*hit, eventSeconds_);
}

void ModelView::stampAt(const SurfaceHit& hit, double seconds)
{
  const double started = nowMs();
  const float radius = session_->brushSettings().radius;
  std::vector<std::size_t> tiles;
  // Sub-stamps every half radius along a jump, so that a fast stroke leaves no gaps; they
  // interpolate the hit (a chord below the surface is close enough for a brush ball).
  if (lastHit_)
  {
    const float distance = glm::length(hit.position - lastHit_->position);
    const int steps = std::min(64, static_cast<int>(std::floor(distance / (0.5f * radius))));
    for (int i = 1; i <= steps; ++i)
    {
      const float t = static_cast<float>(i) / static_cast<float>(steps + 1);
      SurfaceHit between = hit;
      between.position = lastHit_->position + t * (hit.position - lastHit_->position);
      between.normal = glm::normalize(lastHit_->normal + t * (hit.normal - lastHit_->normal));
      const double at = lastHitSeconds_ + t * (seconds - lastHitSeconds_);
      const StampResult r = session_->stamp(between, at);
      tiles.insert(tiles.end(), r.tiles.begin(), r.tiles.end());
    }
  }
  const StampResult result = session_->stamp(hit, seconds);
  tiles.insert(tiles.end(), result.tiles.begin(), result.tiles.end());
  lastHit_ = hit;
  lastHitSeconds_ = seconds;
  scene_->showBrush(hit, radius);
  if (!tiles.empty())
  {
    scene_->tilesChanged(tiles);
    lastStampMs_ = nowMs() - started;
    emit strandsChanged();
  }
  requestRender();
}

void ModelView::onStrokeEnd()
{
  if (!session_ || !session_->inStroke())
  {
    return;
  }
  SessionEdit edit = session_->endStroke();
  scene_->setPreview(false);
  lastHit_.reset();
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
    scene_->showBrush(*hit, session_->brushSettings().radius);
  }
  else
  {
    scene_->hideBrush();
  }
  requestRender();
}

void ModelView::deleteSelectedStrand()
{
  if (!session_ || !selected_)
  {
    return;
  }
  SessionEdit edit = session_->removeSingleStrand(*selected_);
  selected_.reset();
  tilesChanged({ session_->groom().singleStrandTileIndex() });
  emit selectionChanged();
  emit strandsChanged();
  if (!edit.empty())
  {
    emit editMade(edit);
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
