#include "MainWindow.h"

#include "Autosave.h"
#include "BackgroundLoader.h"
#include "EditCommand.h"
#include "RecentFiles.h"
#include "StatisticsPanel.h"
#include "StylePanel.h"
#include "Timeline.h"
#include "ToolBox.h"

#include "hair/io/StyleIO.h"
#include "hair/iso/ScalarField.h"

#include "StrandFiles.h"
#include "VolumeFiles.h"

#include <QActionGroup>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QProgressDialog>
#include <QRegularExpression>
#include <QSaveFile>
#include <QScrollArea>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <iostream>

namespace follicle::gui
{
MainWindow::MainWindow(WindowOptions options, QWidget* parent)
  : QMainWindow(parent)
  , options_(std::move(options))
  , view_(new ModelView(this))
  , toolBox_(new ToolBox(this))
  , undo_(new QUndoStack(this))
  , loader_(new BackgroundLoader(this))
  , autosave_(new Autosave(session_, options_.recoveryDir, this))
  , previewTimer_(new QTimer(this))
{
  setCentralWidget(view_);
  view_->setSession(&session_);
  auto* dock = new QDockWidget(tr("Toolbox"), this);
  dock->setObjectName("toolbox");
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  auto* scroll = new QScrollArea(dock);
  scroll->setWidget(toolBox_);
  scroll->setWidgetResizable(true);
  scroll->setMinimumWidth(toolBox_->sizeHint().width() + 24);
  dock->setWidget(scroll);
  addDockWidget(Qt::LeftDockWidgetArea, dock);
  auto* mapsDock = new QDockWidget(tr("Maps"), this);
  mapsDock->setObjectName("maps");
  mapsDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  mapsDock->setWidget(toolBox_->mapPreviews());
  addDockWidget(Qt::LeftDockWidgetArea, mapsDock);
  statistics_ = new StatisticsPanel(this);
  auto* statisticsDock = new QDockWidget(tr("Statistics"), this);
  statisticsDock->setObjectName("statistics");
  statisticsDock->setWidget(statistics_);
  addDockWidget(Qt::RightDockWidgetArea, statisticsDock);
  statisticsDock->hide(); // View > Statistics
  stylePanel_ = new StylePanel(this);
  auto* styleDock = new QDockWidget(tr("Style"), this);
  styleDock->setObjectName("style");
  auto* styleScroll = new QScrollArea(styleDock);
  styleScroll->setWidget(stylePanel_);
  styleScroll->setWidgetResizable(true);
  styleDock->setWidget(styleScroll);
  // Beside the toolbox, as a tab: the view keeps its width; View > Style Panel raises it.
  addDockWidget(Qt::LeftDockWidgetArea, styleDock);
  tabifyDockWidget(dock, styleDock);
  dock->raise();
  connect(stylePanel_, &StylePanel::edited, this, &MainWindow::editParameters);
  statisticsTimer_ = new QTimer(this);
  statisticsTimer_->setSingleShot(true);
  statisticsTimer_->setInterval(150);
  connect(statisticsTimer_,
    &QTimer::timeout,
    this,
    [this, statisticsDock]
    {
      if (statisticsDock->isVisible() && session_.ready() && !session_.inStroke())
      {
        statistics_->refresh(session_);
      }
    });
  connect(statisticsDock,
    &QDockWidget::visibilityChanged,
    this,
    [this](bool visible)
    {
      if (visible)
      {
        statisticsTimer_->start();
      }
    });

  buildMenus();
  buildStatusBar();
  buildTimeline();

  connect(loader_, &BackgroundLoader::finished, this, &MainWindow::loadFinished);
  connect(autosave_,
    &Autosave::failed,
    this,
    [this](const QString& message)
    {
      std::cerr << "follicle: autosave failed: " << message.toStdString() << '\n';
      statusBar()->showMessage(tr("Autosave failed: %1").arg(message), 5000);
    });
  connect(toolBox_, &ToolBox::settingsChanged, this, &MainWindow::applyToolSettings);
  connect(toolBox_, &ToolBox::toolChanged, this, &MainWindow::applyToolSettings);
  connect(toolBox_,
    &ToolBox::growthTimeChanged,
    this,
    [this](float time)
    {
      if (!session_.ready() || loader_->busy())
      {
        return;
      }
      QElapsedTimer timer;
      timer.start();
      session_.setGrowthTime(time);
      view_->groomChanged();
      stylePanel_->showParameters(parametersOf(session_.style()));
      lastUpdateMs_ = static_cast<double>(timer.nsecsElapsed()) / 1e6;
      updateStatus();
      updateTitle();
      autosave_->schedule();
    });
  connect(view_, &ModelView::editMade, this, &MainWindow::onEdit);
  connect(view_,
    &ModelView::strandsChanged,
    this,
    [this]
    {
      lastUpdateMs_ = view_->lastStampMilliseconds();
      updateStatus();
      if (!previewTimer_->isActive())
      {
        previewTimer_->start();
      }
    });
  connect(view_, &ModelView::frameShown, this, &MainWindow::updateStatus);
  connect(view_,
    &ModelView::statusMessage,
    this,
    [this](const QString& message) { statusBar()->showMessage(message, 8000); });
  connect(undo_, &QUndoStack::cleanChanged, this, [this](bool) { updateTitle(); });

  // Map previews are redrawn at most ten times a second while painting.
  previewTimer_->setSingleShot(true);
  previewTimer_->setInterval(100);
  connect(previewTimer_,
    &QTimer::timeout,
    this,
    [this]
    {
      if (session_.ready())
      {
        toolBox_->showMaps(session_.style());
        view_->mapsChanged();
      }
    });
  resize(1280, 860);
  applyToolSettings();
  updateTitle();
}

MainWindow::~MainWindow()
{
  // The undo stack, a child, signals as it dies; this window is half gone by then.
  undo_->disconnect(this);
  loader_->disconnect(this);
  previewTimer_->stop();
}

void MainWindow::updateTitle()
{
  QString name = session_.stylePath().empty()
    ? tr("untitled style")
    : QString::fromStdString(session_.stylePath().filename().string());
  setWindowTitle(tr("%1%2 — Follicle").arg(name, session_.modified() ? "*" : ""));
}

void MainWindow::showError(const QString& title, const QString& message)
{
  lastError_ = message;
  std::cerr << "follicle: " << title.toStdString() << ": " << message.toStdString() << '\n';
  if (!quiet_)
  {
    QMessageBox::warning(this, title, message);
  }
}

void MainWindow::applyToolSettings()
{
  session_.brushSettings() = toolBox_->settings();
  session_.setMirror(toolBox_->mirror());
  view_->setBrushSize(toolBox_->brushSize());
  view_->setTool(toolBox_->tool());
  view_->brushChanged();
  if (toolLabel_)
  {
    toolLabel_->setText(toolBox_->toolName());
  }
}

void MainWindow::onEdit(const SessionEdit& edit)
{
  undo_->push(
    new EditCommand(session_, edit, [this](const EditResult& result) { afterEdit(result); }));
  toolBox_->showMaps(session_.style());
  view_->mapsChanged();
  afterChange();
}

void MainWindow::afterEdit(const EditResult& result)
{
  switch (result.scope)
  {
    case ParameterScope::Grower:
      view_->sessionRebuilt(false); // a new grower: every actor anew, the camera kept
      break;
    case ParameterScope::Growth:
      view_->groomChanged();
      break;
    case ParameterScope::Appearance:
    case ParameterScope::Unchanged:
      break;
  }
  if (result.scope != ParameterScope::Unchanged)
  {
    const hair::Style& style = session_.style();
    view_->scene()->setShading(shadingOf(style.appearance), style.appearance);
    showStyle();
  }
  if (!result.tiles.empty())
  {
    view_->tilesChanged(result.tiles);
  }
  view_->mapsChanged();
  view_->requestRender();
  toolBox_->showMaps(session_.style());
  afterChange();
}

void MainWindow::editParameters(const StyleParameters& parameters, const QString& field)
{
  if (!session_.ready() || loader_->busy() || session_.inStroke())
  {
    stylePanel_->showParameters(parametersOf(session_.style()));
    return;
  }
  const StyleParameters before = parametersOf(session_.style());
  hair::Style probe = session_.style();
  setParametersOf(probe, parameters);
  SessionEdit edit;
  QElapsedTimer timer;
  timer.start();
  try
  {
    // The file format's own rules, so that the panel refuses what a file could not hold.
    hair::checkStyleParameters(probe, "Style panel");
    edit = session_.editParameters(parameters, tr("Change %1").arg(field).toStdString());
  }
  catch (const std::exception& e)
  {
    const QString message = QString::fromStdString(e.what());
    std::cerr << "follicle: refused: " << message.toStdString() << '\n';
    stylePanel_->showParameters(before);
    stylePanel_->setMessage(message);
    statusBar()->showMessage(message, 8000); // seen even when the Style tab is not raised
    return;
  }
  if (edit.empty())
  {
    return;
  }
  lastUpdateMs_ = static_cast<double>(timer.nsecsElapsed()) / 1e6;
  EditResult result;
  result.scope = scopeOf(before, parameters);
  undo_->push(new EditCommand(session_, edit, [this](const EditResult& r) { afterEdit(r); }));
  afterEdit(result);
  statusBar()->showMessage(tr("%1 changed; regrown.").arg(field), 3000);
}

void MainWindow::showStyle()
{
  const hair::Style& style = session_.style();
  stylePanel_->showParameters(parametersOf(style));
  toolBox_->setModelScale(session_.surfaceSize(), style.growth.maxLength);
  toolBox_->setGrowthTime(
    style.growth.time, std::max(1.0f, style.growth.time), style.growth.maxGrowthRate > 0.0f);
  for (QAction* a : mappingGroup_->actions())
  {
    a->setChecked(a->data().toInt() == static_cast<int>(style.mapping.kind));
  }
}

void MainWindow::afterChange()
{
  updateTitle();
  updateStatus();
  autosave_->schedule();
  statisticsTimer_->start();
}

// --- Loading -------------------------------------------------------------------------------

void MainWindow::open(const LoadRequest& asked, const std::function<void(LoadStatus)>& done)
{
  LoadRequest request = asked;
  // A style opened on the session's own surface shares it (and its distance field and atlas)
  // rather than reading, preparing and measuring it again.
  if (session_.ready() && session_.surface().source == request.surfaceKey())
  {
    request.sameSurface = std::make_shared<const SessionSurface>(session_.surface().share());
  }
  if (!loader_->start(request, options_.threads))
  {
    if (done)
    {
      done(LoadStatus::Failed);
    }
    return;
  }
  loading_ = request;
  loadDone_ = done;
  showProgress();
}

bool MainWindow::openAndWait(const LoadRequest& request)
{
  QEventLoop loop;
  bool ended = false;
  bool loaded = false;
  open(request,
    [&](LoadStatus status)
    {
      ended = true;
      loaded = status == LoadStatus::Loaded;
      loop.quit();
    });
  if (!ended)
  {
    loop.exec();
  }
  return loaded;
}

void MainWindow::showProgress()
{
  progress_ = new QProgressDialog(tr("Loading and growing..."), tr("Cancel"), 0, 100, this);
  // The dialog's own setValue() runs the event loop when it is modal, and a load that ends in
  // there would report from inside it: the worker's progress goes to the bar instead, and the
  // dialog shows itself after the minimum duration.
  auto* bar = new QProgressBar(progress_);
  progress_->setBar(bar);
  progress_->setRange(0, 100);
  progress_->setWindowModality(Qt::WindowModal);
  progress_->setMinimumDuration(400);
  progress_->setAutoClose(false);
  progress_->setAutoReset(false);
  progress_->setValue(0); // not shown yet: starts the minimum duration, runs no events
  connect(loader_, &BackgroundLoader::progressed, bar, &QProgressBar::setValue);
  connect(progress_, &QProgressDialog::canceled, loader_, &BackgroundLoader::cancel);
}

void MainWindow::closeProgress()
{
  if (progress_)
  {
    progress_->disconnect(loader_);
    delete progress_; // now, not later: nothing may stay on screen above what comes next
    progress_ = nullptr;
  }
}

void MainWindow::loadFinished()
{
  // The progress dialog goes first, then the report: a message under a modal progress dialog
  // could not be answered (issue 13).
  closeProgress();
  LoadOutcome outcome = loader_->takeOutcome();
  const LoadRequest request = std::move(loading_);
  const std::function<void(LoadStatus)> done = std::move(loadDone_);
  loading_ = {};
  loadDone_ = {};
  const LoadStatus status = outcome.status;
  switch (status)
  {
    case LoadStatus::Cancelled:
      statusBar()->showMessage(tr("Loading cancelled; the current session is unchanged."), 5000);
      break;
    case LoadStatus::Failed:
      showError(tr("Cannot open"), QString::fromStdString(outcome.error));
      break;
    case LoadStatus::Loaded:
    {
      // A style opened on the animated mesh keeps the animation and its frame.
      const std::shared_ptr<const Animation> animation = session_.animation();
      const int frame = session_.frame();
      timeline_->setPlaying(false);
      adoptLoaded(session_, std::move(outcome), request);
      if (animation && session_.surface().source == animation->restFile())
      {
        session_.setAnimation(animation);
        session_.setFrame(frame);
      }
      showAnimation();
      for (const std::string& path : { request.mesh, request.style })
      {
        if (!path.empty())
        {
          recent_->add(QString::fromStdString(path));
        }
      }
      sessionLoaded();
      break;
    }
  }
  if (done)
  {
    done(status);
  }
}

void MainWindow::sessionLoaded()
{
  undo_->clear();
  const hair::Style& style = session_.style();
  view_->scene()->setShading(shadingOf(style.appearance), style.appearance);
  view_->sessionRebuilt();
  stylePanel_->setMessage({});
  showStyle();
  toolBox_->showMaps(style);
  autosave_->markSaved();
  updateStatus();
  updateTitle();
  statisticsTimer_->start();
}

LoadRequest MainWindow::currentSurface() const
{
  return LoadRequest::fromSurfaceKey(session_.surface().source);
}

std::string MainWindow::currentStylePath() const
{
  return session_.stylePath().string();
}

void MainWindow::openStyleDialog()
{
  if (!maybeSave())
  {
    return;
  }
  const QString path =
    QFileDialog::getOpenFileName(this, tr("Open style"), {}, tr("Follicle style (*.json)"));
  if (path.isEmpty())
  {
    return;
  }
  LoadRequest request = currentSurface();
  request.style = path.toStdString();
  open(request);
}

void MainWindow::openMeshDialog()
{
  if (!maybeSave())
  {
    return;
  }
  const QString path = QFileDialog::getOpenFileName(
    this, tr("Open mesh"), {}, tr("Meshes (*.obj *.ply *.stl *.off *.vtp)"));
  if (path.isEmpty())
  {
    return;
  }
  LoadRequest request;
  request.mesh = path.toStdString();
  request.style = currentStylePath();
  open(request);
}

void MainWindow::openVolumeDialog()
{
  if (!maybeSave())
  {
    return;
  }
  const QString path = QFileDialog::getOpenFileName(
    this, tr("Open volume"), {}, tr("Scalar volumes (*.vti *.mha *.mhd *.vts *.vtu *.vtk)"));
  if (path.isEmpty())
  {
    return;
  }
  // The isovalue is chosen within the field's range, read once here.
  std::pair<float, float> range{ 0.0f, 1.0f };
  try
  {
    const hair::Volume volume = readVolumeFile(path.toStdString());
    range = hair::valueRange(*volume.values()); // grid, hexahedra or finite elements
  }
  catch (const std::exception& e)
  {
    showError(tr("Cannot open the volume"), QString::fromStdString(e.what()));
    return;
  }
  bool ok = false;
  const double iso = QInputDialog::getDouble(this,
    tr("Isovalue"),
    tr("Grow on the isosurface at (%1 to %2):").arg(range.first).arg(range.second),
    0.5 * (range.first + range.second),
    range.first,
    range.second,
    4,
    &ok);
  if (!ok)
  {
    return;
  }
  LoadRequest request;
  request.volume = path.toStdString();
  request.iso = static_cast<float>(iso);
  request.style = currentStylePath();
  open(request);
}

void MainWindow::openParametric(const QString& name)
{
  if (!maybeSave())
  {
    return;
  }
  LoadRequest request;
  request.surface = name.toStdString();
  open(request);
}

void MainWindow::openRecent(const QString& path)
{
  if (!maybeSave())
  {
    return;
  }
  LoadRequest request;
  if (path.endsWith(".json", Qt::CaseInsensitive))
  {
    request = currentSurface();
    request.style = path.toStdString();
  }
  else
  {
    request.mesh = path.toStdString();
  }
  open(request);
}

// --- Editing the style ---------------------------------------------------------------------

void MainWindow::newStyle()
{
  if (!session_.ready() || !maybeSave())
  {
    return;
  }
  session_.setStyle(hair::makeEmptyStyle(256));
  session_.setStylePath({});
  sessionLoaded();
}

void MainWindow::setMapping(hair::MappingKind kind)
{
  if (!session_.ready() || session_.style().mapping.kind == kind)
  {
    return;
  }
  // As the Style panel's mapping.kind: one undoable edit, refused with a message when the
  // surface cannot take the mapping.
  StyleParameters parameters = parametersOf(session_.style());
  parameters.mapping.kind = kind;
  editParameters(parameters, QStringLiteral("mapping.kind"));
  showStyle();
}

// --- Saving and exporting ------------------------------------------------------------------

bool MainWindow::saveStyleTo(const QString& path)
{
  try
  {
    hair::saveStyle(session_.style(), path.toStdString());
  }
  catch (const std::exception& e)
  {
    showError(tr("Cannot save the style"), QString::fromStdString(e.what()));
    return false;
  }
  session_.setStylePath(path.toStdString());
  session_.setModified(false);
  undo_->setClean();
  recent_->add(path);
  updateTitle();
  statusBar()->showMessage(tr("Saved %1").arg(path), 3000);
  return true;
}

bool MainWindow::save()
{
  if (session_.stylePath().empty())
  {
    return saveAs();
  }
  return saveStyleTo(QString::fromStdString(session_.stylePath().string()));
}

bool MainWindow::saveAs()
{
  const QString path =
    QFileDialog::getSaveFileName(this, tr("Save style"), {}, tr("Follicle style (*.json)"));
  return !path.isEmpty() && saveStyleTo(path);
}

bool MainWindow::maybeSave()
{
  if (!session_.modified() || quiet_)
  {
    return true;
  }
  const auto answer = QMessageBox::question(this,
    tr("Unsaved changes"),
    tr("The style has unsaved changes. Save them first?"),
    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Save)
  {
    return save();
  }
  return answer == QMessageBox::Discard;
}

bool MainWindow::exportStrands(const QString& path)
{
  try
  {
    // The style's export settings: units, up axis, widths (by default a share of the model's size).
    const hair::StrandWriteOptions options = hair::strandWriteOptions(
      session_.style().exports, hair::pointsDiagonal(session_.grower().displayMesh().positions));
    writeStrandFile(session_.groom(), path.toStdString(), options);
  }
  catch (const std::exception& e)
  {
    showError(tr("Cannot export the strands"), QString::fromStdString(e.what()));
    return false;
  }
  statusBar()->showMessage(tr("Exported %1").arg(path), 3000);
  return true;
}

void MainWindow::exportDialog()
{
  const QString vtp = tr("VTK poly data (*.vtp)");
  QString filter = vtp;
  QString path = QFileDialog::getSaveFileName(this,
    tr("Export strands"),
    {},
    vtp + ";;" + tr("cyHair (*.hair);;OBJ polylines (*.obj);;USD curves (*.usda)"),
    &filter);
  if (path.isEmpty())
  {
    return;
  }
  if (QFileInfo(path).suffix().isEmpty())
  {
    // The chosen filter's extension, as "name (*.ext)" gives it.
    path += filter.mid(filter.lastIndexOf("*.") + 1).chopped(1);
  }
  exportStrands(path);
}

QImage MainWindow::screenshot()
{
  view_->renderNow();
  return grab().toImage();
}

bool MainWindow::saveScreenshot(const QString& path)
{
  QSaveFile file(path); // a temporary file renamed over the target on commit
  if (!file.open(QIODevice::WriteOnly) || !screenshot().save(&file, "PNG") || !file.commit())
  {
    showError(tr("Cannot save the screenshot"), tr("%1: %2").arg(path, file.errorString()));
    return false;
  }
  return true;
}

void MainWindow::screenshotDialog()
{
  const QString path =
    QFileDialog::getSaveFileName(this, tr("Save screenshot"), {}, tr("PNG image (*.png)"));
  if (!path.isEmpty())
  {
    saveScreenshot(path);
  }
}

// --- Autosave and recovery -----------------------------------------------------------------

QString MainWindow::recoveryStylePath() const
{
  return autosave_->styleFile();
}

void MainWindow::autosave()
{
  autosave_->saveNow();
}

bool MainWindow::offerRecovery()
{
  if (options_.noRecovery)
  {
    return false;
  }
  const std::optional<RecoveryRecord> record = autosave_->leftBehind();
  if (!record)
  {
    return false;
  }
  if (options_.askToRecover && !quiet_ &&
    QMessageBox::question(this,
      tr("Recover unsaved work?"),
      tr("Follicle did not close cleanly last time. Recover the style it autosaved?")) !=
      QMessageBox::Yes)
  {
    autosave_->clear();
    return false;
  }
  LoadRequest request = LoadRequest::fromSurfaceKey(record->surface.toStdString());
  request.style = record->styleFile.toStdString();
  if (!openAndWait(request))
  {
    return false;
  }
  session_.setStylePath(record->originalStyle.toStdString());
  session_.setModified(true);
  updateTitle();
  statusBar()->showMessage(tr("Recovered the autosaved style."), 5000);
  return true;
}

void MainWindow::closeEvent(QCloseEvent* event)
{
  if (!maybeSave())
  {
    event->ignore();
    return;
  }
  autosave_->clear();
  event->accept();
}

// --- Animation (issue 20) ----------------------------------------------------------------

bool MainWindow::loadAnimation(const QString& pattern)
{
  if (!session_.ready() || loader_->busy() || session_.inStroke())
  {
    showError(tr("Cannot load the animation"), tr("%1: no session to animate yet").arg(pattern));
    return false;
  }
  timeline_->setPlaying(false);
  QElapsedTimer timer;
  timer.start();
  try
  {
    session_.setAnimation(Animation::load(pattern.toStdString(), session_.surface()));
  }
  catch (const std::exception& e)
  {
    showError(tr("Cannot load the animation"), QString::fromStdString(e.what()));
    return false;
  }
  showAnimation();
  view_->poseChanged();
  statusBar()->showMessage(tr("Animation of %1 frames loaded in %2 ms; painting edits the rest "
                              "pose, every frame follows.")
                             .arg(session_.animation()->frameCount())
                             .arg(timer.elapsed()),
    8000);
  return true;
}

void MainWindow::loadAnimationDialog()
{
  const QString path = QFileDialog::getOpenFileName(this,
    tr("Load animation: one frame file of the mesh's topology, or a .pvd"),
    {},
    tr("Frames and collections (*.obj *.ply *.stl *.vtp *.off *.pvd)"));
  if (path.isEmpty())
  {
    return;
  }
  // One frame stands for its siblings: frame_0012.off → frame_*.off (its digits as a glob).
  QString pattern = path;
  if (!path.endsWith(".pvd", Qt::CaseInsensitive))
  {
    const QFileInfo info(path);
    QString name = info.fileName();
    name.replace(QRegularExpression("[0-9]+(?=[^0-9]*$)"), "*");
    pattern = info.dir().filePath(name);
  }
  loadAnimation(pattern);
}

void MainWindow::showFrame(int frame)
{
  if (!session_.ready() || loader_->busy() || session_.inStroke() || !session_.animation())
  {
    return;
  }
  QElapsedTimer timer;
  timer.start();
  try
  {
    session_.setFrame(frame);
  }
  catch (const std::exception& e)
  {
    timeline_->setPlaying(false);
    showError(tr("Cannot show the frame"), QString::fromStdString(e.what()));
    return;
  }
  const double growMs = static_cast<double>(timer.nsecsElapsed()) / 1e6;
  view_->poseChanged();
  timeline_->showFrame(session_.frame());
  timer.restart();
  view_->renderNow();
  const double drawMs = static_cast<double>(timer.nsecsElapsed()) / 1e6;
  lastUpdateMs_ = growMs;
  if (timeline_->playing())
  {
    ++play_.frames;
    play_.growMs += growMs;
    play_.drawMs += drawMs;
    updateAnimationStatus();
  }
  updateStatus();
}

void MainWindow::showAnimation()
{
  QStringList names;
  if (const auto& animation = session_.animation())
  {
    for (std::size_t i = 0; i < animation->frameCount(); ++i)
    {
      names << QString::fromStdString(animation->frameName(i));
    }
  }
  timeline_->setFrames(names);
  timeline_->showFrame(session_.frame());
  timelineDock_->setVisible(!names.isEmpty());
  animationLabel_->setVisible(false);
}

void MainWindow::updateAnimationStatus()
{
  play_.seconds = static_cast<double>(playClock_.elapsed()) / 1000.0;
  play_.dropped = timeline_->droppedFrames();
  play_.shown = view_->framesShown() - shownAtPlay_;
  const double frames = std::max(1, play_.frames);
  const double growMs = play_.growMs / frames;
  const double drawMs = play_.drawMs / frames;
  const double onScreen =
    play_.seconds > 0.0 ? static_cast<double>(play_.shown) / play_.seconds : 0.0;
  animationLabel_->setVisible(showTimings_);
  animationLabel_->setText(tr("growth %1 fps (%2 ms), drawing %3 fps (%4 ms), %5 on screen, "
                              "%6 dropped")
                             .arg(growMs > 0.0 ? 1000.0 / growMs : 0.0, 0, 'f', 1)
                             .arg(growMs, 0, 'f', 0)
                             .arg(drawMs > 0.0 ? 1000.0 / drawMs : 0.0, 0, 'f', 1)
                             .arg(drawMs, 0, 'f', 0)
                             .arg(onScreen, 0, 'f', 1)
                             .arg(play_.dropped));
}

void MainWindow::buildTimeline()
{
  timeline_ = new Timeline(this);
  timelineDock_ = new QDockWidget(tr("Timeline"), this);
  timelineDock_->setObjectName("timeline");
  timelineDock_->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  timelineDock_->setWidget(timeline_);
  addDockWidget(Qt::BottomDockWidgetArea, timelineDock_);
  timelineDock_->hide(); // shown with an animation
  animationLabel_ = new QLabel(this);
  animationLabel_->setObjectName("animation-label");
  animationLabel_->hide();
  statusBar()->addPermanentWidget(animationLabel_);
  connect(timeline_, &Timeline::frameRequested, this, &MainWindow::showFrame);
  connect(timeline_,
    &Timeline::playingChanged,
    this,
    [this](bool playing)
    {
      if (playing)
      {
        play_ = PlayReport{};
        playClock_.start();
        shownAtPlay_ = view_->framesShown();
        return;
      }
      if (play_.frames == 0)
      {
        return;
      }
      updateAnimationStatus();
      const double frames = play_.frames;
      std::cerr << "follicle: played " << play_.frames << " frames of "
                << session_.groom().strandCount() << " strands in " << play_.seconds
                << " s: growth " << 1000.0 * frames / play_.growMs << " fps ("
                << play_.growMs / frames << " ms a frame), drawing "
                << 1000.0 * frames / play_.drawMs << " fps (" << play_.drawMs / frames << " ms), "
                << static_cast<double>(play_.shown) / play_.seconds << " fps on screen, "
                << play_.dropped << " frames dropped\n";
    });
}
} // namespace follicle::gui
