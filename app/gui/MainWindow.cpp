#include "MainWindow.h"

#include "EditCommand.h"
#include "StatisticsPanel.h"
#include "ToolBox.h"

#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"

#include "vtkHairStrandSource.h"
#include "vtkHairVolumeReader.h"

#include "hair/io/StyleIO.h"
#include "hair/iso/ScalarField.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QInputDialog>
#include <QJsonDocument>
#include <QJsonObject>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSaveFile>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTextBrowser>
#include <QTimer>
#include <QUndoStack>
#include <QtConcurrent/QtConcurrentRun>

#include <vtkNew.h>
#include <vtkXMLPolyDataWriter.h>

#include <filesystem>
#include <iostream>

namespace follicle::gui
{
namespace
{
const char* const kShortcuts = R"(<h3>Tools</h3>
<table>
<tr><td><b>P</b></td><td>placement brush (density, length, growth rate)</td></tr>
<tr><td><b>C</b></td><td>colour brush</td></tr>
<tr><td><b>B</b></td><td>comb brush (direction from the stroke, amount from its speed)</td></tr>
<tr><td><b>E</b></td><td>eraser</td></tr>
<tr><td><b>S</b></td><td>single strands: click to place, click a root to select</td></tr>
<tr><td><b>N</b></td><td>navigate</td></tr>
<tr><td><b>[</b> / <b>]</b></td><td>smaller / larger brush</td></tr>
<tr><td><b>Delete</b></td><td>delete the selected strand</td></tr>
</table>
<h3>Camera</h3>
<table>
<tr><td>Alt + left drag, right drag</td><td>rotate</td></tr>
<tr><td>middle drag, Shift + right drag</td><td>pan</td></tr>
<tr><td>wheel</td><td>zoom</td></tr>
<tr><td><b>Home</b></td><td>reset the camera</td></tr>
</table>
<h3>Files and editing</h3>
<table>
<tr><td><b>Ctrl+O</b></td><td>open style</td></tr>
<tr><td><b>Ctrl+Shift+O</b></td><td>open mesh</td></tr>
<tr><td><b>Ctrl+S</b> / <b>Ctrl+Shift+S</b></td><td>save style / save as</td></tr>
<tr><td><b>Ctrl+E</b></td><td>export strands</td></tr>
<tr><td><b>Ctrl+Z</b> / <b>Ctrl+Shift+Z</b></td><td>undo / redo a stroke</td></tr>
<tr><td><b>F1</b></td><td>this list</td></tr>
</table>)";

/// A menu entry with a shortcut that runs @p run (Qt 5's addAction overloads put the shortcut
/// last, after the functor; this reads in menu order).
template<typename Receiver, typename Run>
QAction* addEntry(QMenu* menu,
  const QString& text,
  const QKeySequence& shortcut,
  Receiver* context,
  Run run)
{
  QAction* action = menu->addAction(text);
  action->setShortcut(shortcut);
  QObject::connect(action, &QAction::triggered, context, run);
  return action;
}

/// What MainWindow remembers of a request's surface: a mesh path, "surface:NAME" or
/// "volume:ISO@PATH" (surfaceRequest reads it back).
QString surfaceKey(const OpenRequest& request)
{
  return !request.volume.isEmpty()
    ? QString("volume:%1@%2").arg(request.iso, 0, 'g', 9).arg(request.volume)
    : (request.mesh.isEmpty() ? "surface:" + request.surface : request.mesh);
}

/// The surface part of an OpenRequest from what MainWindow remembers of it: a mesh path,
/// "surface:NAME" or "volume:ISO@PATH".
OpenRequest surfaceRequest(const QString& remembered)
{
  OpenRequest request;
  if (remembered.startsWith("surface:"))
  {
    request.surface = remembered.mid(8);
  }
  else if (remembered.startsWith("volume:"))
  {
    const QString rest = remembered.mid(7);
    const int at = rest.indexOf('@');
    request.iso = rest.left(at).toFloat();
    request.volume = rest.mid(at + 1);
  }
  else
  {
    request.mesh = remembered;
  }
  return request;
}

/// What a worker thread hands back: a grown session, or the reason it is not.
struct LoadResult
{
  SessionSurface surface;
  std::unique_ptr<hair::Style> style;
  std::unique_ptr<hair::HairGrower> grower;
  hair::Groom groom;
  QString error;
  bool cancelled = false;
};

/// Loads and grows off the GUI thread, tile batch by tile batch, so it reports and cancels.
/// @p same: the session's surface when the request names it again (a style opened on it), shared
/// rather than read, prepared and given a distance field again.
std::shared_ptr<LoadResult> loadAndGrow(const OpenRequest& request,
  const std::shared_ptr<std::atomic<int>>& progress,
  const std::shared_ptr<std::atomic<bool>>& cancel,
  int threads,
  const std::shared_ptr<SessionSurface>& same)
{
  auto result = std::make_shared<LoadResult>();
  try
  {
    if (same)
    {
      result->surface = same->share();
    }
    else if (!request.volume.isEmpty())
    {
      result->surface = loadVolumeSurface(request.volume.toStdString(), request.iso);
    }
    else if (!request.mesh.isEmpty())
    {
      result->surface = loadMeshSurface(request.mesh.toStdString());
    }
    else
    {
      result->surface = parametricSurface(request.surface.toStdString());
    }
    progress->store(10);
    result->style = std::make_unique<hair::Style>(request.style.isEmpty()
        ? hair::makeEmptyStyle(256)
        : hair::loadStyle(request.style.toStdString()));
    result->grower = makeGrower(result->surface, *result->style);
    progress->store(20);
    result->groom = result->grower->emptyGroom();
    const std::size_t tiles = result->groom.tileCount();
    const std::size_t batch = std::max<std::size_t>(16, tiles / 40);
    for (std::size_t first = 0; first < tiles; first += batch)
    {
      if (cancel->load())
      {
        result->cancelled = true;
        return result;
      }
      std::vector<std::size_t> ids;
      for (std::size_t t = first; t < std::min(tiles, first + batch); ++t)
      {
        ids.push_back(t);
      }
      result->grower->regrowTiles(result->groom, ids, threads);
      progress->store(20 + static_cast<int>(80 * std::min(tiles, first + batch) / tiles));
    }
  }
  catch (const std::exception& e)
  {
    result->error = QString::fromStdString(e.what());
  }
  return result;
}
} // namespace

MainWindow::MainWindow(WindowOptions options, QWidget* parent)
  : QMainWindow(parent)
  , options_(std::move(options))
  , view_(new ModelView(this))
  , toolBox_(new ToolBox(this))
  , undo_(new QUndoStack(this))
  , autosaveTimer_(new QTimer(this))
  , previewTimer_(new QTimer(this))
{
  if (options_.recoveryDir.isEmpty())
  {
    options_.recoveryDir =
      QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + "/recovery";
  }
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

  connect(toolBox_, &ToolBox::settingsChanged, this, &MainWindow::applyToolSettings);
  connect(toolBox_, &ToolBox::toolChanged, this, &MainWindow::applyToolSettings);
  connect(toolBox_,
    &ToolBox::growthTimeChanged,
    this,
    [this](float time)
    {
      if (!session_.ready() || busy_)
      {
        return;
      }
      QElapsedTimer timer;
      timer.start();
      session_.setGrowthTime(time);
      view_->groomChanged();
      lastUpdateMs_ = static_cast<double>(timer.nsecsElapsed()) / 1e6;
      updateStatus();
      updateTitle();
      autosaveTimer_->start();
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
  connect(view_, &ModelView::frameRendered, this, [this](double) { updateStatus(); });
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
  // Autosave a moment after the last change, never during a stroke.
  autosaveTimer_->setSingleShot(true);
  autosaveTimer_->setInterval(1500);
  connect(autosaveTimer_,
    &QTimer::timeout,
    this,
    [this]
    {
      if (session_.inStroke())
      {
        autosaveTimer_->start();
        return;
      }
      autosave();
    });
  resize(1280, 860);
  applyToolSettings();
  updateTitle();
}

MainWindow::~MainWindow()
{
  // The undo stack, a child, signals as it dies; this window is half gone by then.
  undo_->disconnect(this);
  autosaveTimer_->stop();
  previewTimer_->stop();
}

void MainWindow::buildMenus()
{
  QMenu* file = menuBar()->addMenu(tr("&File"));
  addEntry(file, tr("&New Style"), QKeySequence(QKeySequence::New), this, &MainWindow::newStyle);
  addEntry(file,
    tr("&Open Style..."),
    QKeySequence(QKeySequence::Open),
    this,
    &MainWindow::openStyleDialog);
  addEntry(
    file, tr("Open &Mesh..."), QKeySequence(tr("Ctrl+Shift+O")), this, &MainWindow::openMeshDialog);
  addEntry(file, tr("Open &Volume..."), QKeySequence(), this, &MainWindow::openVolumeDialog);
  QMenu* parametric = file->addMenu(tr("Open &Parametric Surface"));
  for (const char* name : { "sphere", "ellipsoid", "cylinder", "torus" })
  {
    parametric->addAction(QString(name),
      this,
      [this, name]
      {
        if (maybeSave())
        {
          OpenRequest request;
          request.surface = QString(name);
          open(request);
        }
      });
  }
  recentMenu_ = file->addMenu(tr("&Recent Files"));
  rebuildRecentMenu();
  file->addSeparator();
  addEntry(file, tr("&Save Style"), QKeySequence(QKeySequence::Save), this, &MainWindow::save);
  addEntry(
    file, tr("Save Style &As..."), QKeySequence((tr("Ctrl+Shift+S"))), this, &MainWindow::saveAs);
  addEntry(file,
    tr("&Export Strands..."),
    QKeySequence(tr("Ctrl+E")),
    this,
    [this]
    {
      const QString path =
        QFileDialog::getSaveFileName(this, tr("Export strands"), {}, tr("VTK poly data (*.vtp)"));
      if (!path.isEmpty())
      {
        exportStrands(path);
      }
    });
  addEntry(file,
    tr("Save Screens&hot..."),
    QKeySequence(tr("F12")),
    this,
    [this]
    {
      const QString path =
        QFileDialog::getSaveFileName(this, tr("Save screenshot"), {}, tr("PNG image (*.png)"));
      if (!path.isEmpty())
      {
        saveScreenshot(path);
      }
    });
  file->addSeparator();
  addEntry(file, tr("&Quit"), QKeySequence(QKeySequence::Quit), this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undo_->createUndoAction(this, tr("&Undo"));
  undo->setShortcuts({ QKeySequence(tr("Ctrl+Z")) });
  QAction* redo = undo_->createRedoAction(this, tr("&Redo"));
  redo->setShortcuts({ QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence(tr("Ctrl+Y")) });
  edit->addAction(undo);
  edit->addAction(redo);
  addEntry(edit,
    tr("&Delete Strand"),
    QKeySequence(QKeySequence::Delete),
    view_,
    &ModelView::deleteSelectedStrand);

  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  struct BrushKey
  {
    const char* name;
    const char* key;
    hair::BrushKind kind;
  };
  for (const BrushKey& b : { BrushKey{ "&Placement Brush", "P", hair::BrushKind::Placement },
         BrushKey{ "&Colour Brush", "C", hair::BrushKind::Colour },
         BrushKey{ "Com&b Brush", "B", hair::BrushKind::Comb },
         BrushKey{ "&Eraser", "E", hair::BrushKind::Eraser } })
  {
    const hair::BrushKind kind = b.kind;
    addEntry(tools,
      tr(b.name),
      QKeySequence((b.key)),
      this,
      [this, kind] { toolBox_->selectBrush(kind); });
  }
  addEntry(tools,
    tr("&Single Strands"),
    QKeySequence(("S")),
    this,
    [this] { toolBox_->selectTool(Tool::Strand); });
  addEntry(tools,
    tr("&Navigate"),
    QKeySequence(("N")),
    this,
    [this] { toolBox_->selectTool(Tool::Navigate); });
  tools->addSeparator();
  addEntry(tools,
    tr("Smaller Brush"),
    QKeySequence(("[")),
    this,
    [this] { toolBox_->scaleRadius(1.0 / 1.2); });
  addEntry(
    tools, tr("Larger Brush"), QKeySequence(("]")), this, [this] { toolBox_->scaleRadius(1.2); });

  QMenu* view = menuBar()->addMenu(tr("&View"));
  auto* shading = new QActionGroup(this);
  QAction* flat = view->addAction(tr("&Flat Strands"));
  QAction* lit = view->addAction(tr("&Kajiya-Kay Strands"));
  for (QAction* a : { flat, lit })
  {
    a->setCheckable(true);
    shading->addAction(a);
  }
  lit->setChecked(true);
  connect(shading,
    &QActionGroup::triggered,
    this,
    [this, lit](QAction* a)
    {
      view_->scene()->setShading(a == lit ? StrandShading::KajiyaKay : StrandShading::Flat,
        session_.ready() ? session_.style().appearance.rootToTip : 0.0);
      view_->requestRender();
    });
  view->addSeparator();
  auto* layers = new QActionGroup(this);
  struct LayerEntry
  {
    const char* name;
    SurfaceLayer layer;
  };
  for (const LayerEntry& l : { LayerEntry{ "Surface: &Skin", SurfaceLayer::Skin },
         LayerEntry{ "Surface: Placement &Map", SurfaceLayer::Placement },
         LayerEntry{ "Surface: C&olour Map", SurfaceLayer::Colour },
         LayerEntry{ "Surface: Co&mb Map", SurfaceLayer::Comb },
         LayerEntry{ "Surface: &Area Distortion", SurfaceLayer::AreaDistortion },
         LayerEntry{ "Surface: S&tretch Distortion", SurfaceLayer::StretchDistortion },
         LayerEntry{ "Surface: An&gle Distortion", SurfaceLayer::AngleDistortion },
         LayerEntry{ "Surface: &Hidden", SurfaceLayer::Hidden } })
  {
    QAction* a = view->addAction(tr(l.name));
    a->setCheckable(true);
    a->setChecked(l.layer == SurfaceLayer::Skin);
    layers->addAction(a);
    const SurfaceLayer layer = l.layer;
    connect(a,
      &QAction::triggered,
      this,
      [this, layer]
      {
        if (session_.ready())
        {
          view_->scene()->setSurfaceLayer(layer, session_);
          view_->requestRender();
        }
      });
  }
  view->addSeparator();
  QAction* volume = view->addAction(tr("Show Bounding &Volume"));
  volume->setCheckable(true);
  connect(volume,
    &QAction::toggled,
    this,
    [this](bool on)
    {
      view_->scene()->setShowVolume(on);
      view_->requestRender();
    });
  if (auto* dock = findChild<QDockWidget*>("statistics"))
  {
    QAction* toggle = dock->toggleViewAction();
    toggle->setText(tr("&Statistics Panel"));
    toggle->setShortcut(QKeySequence(tr("Ctrl+I")));
    view->addAction(toggle);
  }
  QAction* strands = view->addAction(tr("Show S&trands"));
  strands->setCheckable(true);
  strands->setChecked(true);
  connect(strands,
    &QAction::toggled,
    this,
    [this](bool on)
    {
      view_->scene()->setShowStrands(on);
      view_->requestRender();
    });
  addEntry(view,
    tr("&Reset Camera"),
    QKeySequence((tr("Home"))),
    this,
    [this]
    {
      view_->resetCamera();
      view_->requestRender();
    });

  QMenu* mapping = menuBar()->addMenu(tr("&Mapping"));
  mappingGroup_ = new QActionGroup(this);
  struct MappingEntry
  {
    const char* name;
    hair::MappingKind kind;
  };
  for (const MappingEntry& m : { MappingEntry{ "&Cylindrical", hair::MappingKind::Cylindrical },
         MappingEntry{ "&Spherical", hair::MappingKind::Spherical },
         MappingEntry{ "Explicit &UV", hair::MappingKind::ExplicitUV },
         MappingEntry{ "&Parametric", hair::MappingKind::Parametric } })
  {
    QAction* a = mapping->addAction(tr(m.name));
    a->setCheckable(true);
    a->setData(static_cast<int>(m.kind));
    mappingGroup_->addAction(a);
    const hair::MappingKind kind = m.kind;
    connect(a, &QAction::triggered, this, [this, kind] { setMapping(kind); });
  }

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  addEntry(help,
    tr("&Keyboard Shortcuts"),
    QKeySequence(QKeySequence::HelpContents),
    this,
    &MainWindow::showShortcuts);
  help->addAction(tr("&About Follicle"),
    this,
    [this]
    {
      QMessageBox::about(this,
        tr("About Follicle"),
        tr("<b>Follicle</b> %1<br>Hair modelling with texture maps, after Baker &amp; King.")
          .arg(QApplication::applicationVersion()));
    });
}

void MainWindow::buildStatusBar()
{
  strandsLabel_ = new QLabel(this);
  strandsLabel_->setMinimumWidth(260);
  updateLabel_ = new QLabel(this);
  fpsLabel_ = new QLabel(this);
  statusBar()->addPermanentWidget(strandsLabel_);
  statusBar()->addPermanentWidget(updateLabel_);
  statusBar()->addPermanentWidget(fpsLabel_);
  updateStatus();
}

void MainWindow::updateStatus()
{
  const hair::Groom& groom = session_.groom();
  strandsLabel_->setText(tr("%1 strands, %2 nodes")
                           .arg(QLocale().toString(static_cast<qulonglong>(groom.strandCount())),
                             QLocale().toString(static_cast<qulonglong>(groom.nodeCount()))));
  updateLabel_->setVisible(showTimings_);
  fpsLabel_->setVisible(showTimings_);
  updateLabel_->setText(tr("last update %1 ms").arg(lastUpdateMs_, 0, 'f', 1));
  const double frame = view_->lastFrameMilliseconds();
  fpsLabel_->setText(frame > 0.0 ? tr("%1 fps").arg(1000.0 / frame, 0, 'f', 1) : tr("– fps"));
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
  if (quiet_)
  {
    std::cerr << "follicle: " << title.toStdString() << ": " << message.toStdString() << '\n';
    return;
  }
  QMessageBox::warning(this, title, message);
}

void MainWindow::applyToolSettings()
{
  session_.brushSettings() = toolBox_->settings();
  view_->setTool(toolBox_->tool());
}

void MainWindow::onEdit(const SessionEdit& edit)
{
  undo_->push(new EditCommand(
    session_, edit, [this](const std::vector<std::size_t>& tiles) { afterTiles(tiles); }));
  toolBox_->showMaps(session_.style());
  view_->mapsChanged();
  updateTitle();
  updateStatus();
  autosaveTimer_->start();
  statisticsTimer_->start();
}

void MainWindow::afterTiles(const std::vector<std::size_t>& tiles)
{
  view_->tilesChanged(tiles);
  view_->mapsChanged();
  toolBox_->showMaps(session_.style());
  updateStatus();
  updateTitle();
  autosaveTimer_->start();
  statisticsTimer_->start();
}

void MainWindow::open(const OpenRequest& request, const std::function<void(bool)>& done)
{
  if (busy_)
  {
    if (done)
    {
      done(false);
    }
    return;
  }
  busy_ = true;
  auto progress = std::make_shared<std::atomic<int>>(0);
  auto cancel = std::make_shared<std::atomic<bool>>(false);
  const int threads = options_.threads;
  auto* dialog = new QProgressDialog(tr("Loading and growing..."), tr("Cancel"), 0, 100, this);
  dialog->setWindowModality(Qt::WindowModal);
  dialog->setMinimumDuration(400);
  dialog->setAutoClose(false);
  dialog->setAutoReset(false);
  auto* poll = new QTimer(dialog);
  connect(
    poll, &QTimer::timeout, dialog, [dialog, progress] { dialog->setValue(progress->load()); });
  poll->start(50);
  connect(dialog, &QProgressDialog::canceled, this, [cancel] { cancel->store(true); });

  auto* watcher = new QFutureWatcher<std::shared_ptr<LoadResult>>(this);
  connect(watcher,
    &QFutureWatcherBase::finished,
    this,
    [=, this]
    {
      const std::shared_ptr<LoadResult> result = watcher->result();
      watcher->deleteLater();
      dialog->deleteLater();
      busy_ = false;
      bool ok = false;
      if (result->cancelled)
      {
        statusBar()->showMessage(tr("Loading cancelled; the current session is unchanged."), 5000);
      }
      else if (!result->error.isEmpty())
      {
        showError(tr("Cannot open"), result->error);
      }
      else
      {
        session_.adopt(std::move(result->surface),
          std::move(result->style),
          std::move(result->grower),
          std::move(result->groom));
        session_.setStylePath(request.style.isEmpty()
            ? std::filesystem::path()
            : std::filesystem::path(request.style.toStdString()));
        meshPath_ = surfaceKey(request);
        if (!request.mesh.isEmpty())
        {
          addRecent(request.mesh);
        }
        if (!request.style.isEmpty())
        {
          addRecent(request.style);
        }
        sessionLoaded();
        ok = true;
      }
      if (done)
      {
        done(ok);
      }
    });
  std::shared_ptr<SessionSurface> same;
  if (session_.ready() && surfaceKey(request) == meshPath_)
  {
    same = std::make_shared<SessionSurface>(session_.surface().share());
  }
  watcher->setFuture(QtConcurrent::run([request, progress, cancel, threads, same]
    { return loadAndGrow(request, progress, cancel, threads, same); }));
}

bool MainWindow::openAndWait(const OpenRequest& request)
{
  QEventLoop loop;
  bool result = false;
  open(request,
    [&](bool ok)
    {
      result = ok;
      loop.quit();
    });
  if (busy_)
  {
    loop.exec();
  }
  return result;
}

void MainWindow::sessionLoaded()
{
  undo_->clear();
  const hair::Style& style = session_.style();
  view_->scene()->setShading(
    style.appearance.kajiyaKay ? StrandShading::KajiyaKay : StrandShading::Flat,
    style.appearance.rootToTip);
  view_->sessionRebuilt();
  const float maxTime = std::max(1.0f, style.growth.time);
  toolBox_->setGrowthTime(style.growth.time, maxTime);
  toolBox_->showMaps(style);
  for (QAction* a : mappingGroup_->actions())
  {
    a->setChecked(a->data().toInt() == static_cast<int>(style.mapping.kind));
  }
  autosavedChange_ = session_.changeCount();
  updateStatus();
  updateTitle();
  statisticsTimer_->start();
}

void MainWindow::setMapping(hair::MappingKind kind)
{
  if (!session_.ready() || session_.style().mapping.kind == kind)
  {
    return;
  }
  const hair::MappingKind previous = session_.style().mapping.kind;
  session_.mutableStyle().mapping.kind = kind;
  try
  {
    session_.rebuild();
  }
  catch (const std::exception& e)
  {
    session_.mutableStyle().mapping.kind = previous;
    session_.rebuild();
    showError(tr("Cannot change the mapping"), QString::fromStdString(e.what()));
  }
  // Edits were recorded against the old mapping's tiles; they still hold (texel values), but
  // regrowing them needs the new grower, which apply() uses: keep the stack.
  sessionLoaded();
  session_.setModified(true);
  updateTitle();
  for (QAction* a : mappingGroup_->actions())
  {
    a->setChecked(a->data().toInt() == static_cast<int>(session_.style().mapping.kind));
  }
}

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
  addRecent(path);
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

bool MainWindow::exportStrands(const QString& path)
{
  try
  {
    vtkNew<vtkHairStrandSource> source;
    source->SetGroom(&session_.groom());
    source->Update();
    const std::filesystem::path target = path.toStdString();
    const std::filesystem::path temporary = hair::temporarySiblingPath(target);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputConnection(source->GetOutputPort());
    writer->SetFileName(temporary.string().c_str());
    writer->SetDataModeToBinary();
    if (writer->Write() != 1)
    {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw hair::Error(path.toStdString() + ": cannot write the strands");
    }
    hair::replaceWithTemporary(temporary, target);
  }
  catch (const std::exception& e)
  {
    showError(tr("Cannot export the strands"), QString::fromStdString(e.what()));
    return false;
  }
  statusBar()->showMessage(tr("Exported %1").arg(path), 3000);
  return true;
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
  OpenRequest request = surfaceRequest(meshPath_);
  request.style = path;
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
  if (!path.isEmpty())
  {
    const QString style = session_.stylePath().empty()
      ? QString()
      : QString::fromStdString(session_.stylePath().string());
    OpenRequest request;
    request.mesh = path;
    request.style = style;
    open(request);
  }
}

void MainWindow::openVolumeDialog()
{
  if (!maybeSave())
  {
    return;
  }
  const QString path = QFileDialog::getOpenFileName(
    this, tr("Open volume"), {}, tr("Scalar volumes (*.vti *.mha *.mhd *.vts)"));
  if (path.isEmpty())
  {
    return;
  }
  // The isovalue is chosen within the field's range, read once here.
  std::pair<float, float> range{ 0.0f, 1.0f };
  try
  {
    const hair::Volume volume = readVolumeFile(path.toStdString());
    range = hair::valueRange(volume.grid ? volume.grid->values : volume.hexes->values);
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
  const QString style = session_.stylePath().empty()
    ? QString()
    : QString::fromStdString(session_.stylePath().string());
  OpenRequest request;
  request.volume = path;
  request.iso = static_cast<float>(iso);
  request.style = style;
  open(request);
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

void MainWindow::addRecent(const QString& path)
{
  QSettings settings;
  QStringList recent = settings.value("recentFiles").toStringList();
  recent.removeAll(QFileInfo(path).absoluteFilePath());
  recent.prepend(QFileInfo(path).absoluteFilePath());
  while (recent.size() > 10)
  {
    recent.removeLast();
  }
  settings.setValue("recentFiles", recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu()
{
  recentMenu_->clear();
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  for (const QString& path : recent)
  {
    recentMenu_->addAction(path,
      this,
      [this, path]
      {
        if (!maybeSave())
        {
          return;
        }
        if (path.endsWith(".json", Qt::CaseInsensitive))
        {
          OpenRequest request = surfaceRequest(meshPath_);
          request.style = path;
          open(request);
        }
        else
        {
          OpenRequest request;
          request.mesh = path;
          open(request);
        }
      });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

QString MainWindow::recoveryStylePath() const
{
  return options_.recoveryDir + "/style.json";
}

void MainWindow::autosave()
{
  if (!session_.ready() || session_.changeCount() == autosavedChange_ || !session_.modified())
  {
    return;
  }
  try
  {
    QDir().mkpath(options_.recoveryDir);
    hair::saveStyle(session_.style(), recoveryStylePath().toStdString());
    QJsonObject info;
    info["surface"] = meshPath_;
    info["style"] = QString::fromStdString(session_.stylePath().string());
    hair::writeFileAtomically((options_.recoveryDir + "/session.json").toStdString(),
      QJsonDocument(info).toJson().toStdString());
    autosavedChange_ = session_.changeCount();
  }
  catch (const std::exception& e)
  {
    statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromStdString(e.what())), 5000);
  }
}

void MainWindow::clearRecovery()
{
  // Only the files autosave writes: the folder may be one the user named.
  const std::filesystem::path dir = options_.recoveryDir.toStdString();
  std::error_code ignored;
  std::filesystem::remove(dir / "session.json", ignored);
  std::filesystem::remove(dir / "style.json", ignored);
  for (const std::string& name : { session_.style().placementFile,
         session_.style().colourFile,
         session_.style().combFile,
         std::string("placement.png"),
         std::string("colour.png"),
         std::string("comb.png") })
  {
    if (!name.empty() && name.find("..") == std::string::npos)
    {
      std::filesystem::remove(dir / name, ignored);
    }
  }
}

bool MainWindow::offerRecovery()
{
  if (options_.noRecovery)
  {
    return false;
  }
  QFile infoFile(options_.recoveryDir + "/session.json");
  if (!infoFile.open(QIODevice::ReadOnly) || !QFileInfo::exists(recoveryStylePath()))
  {
    return false;
  }
  const QJsonObject info = QJsonDocument::fromJson(infoFile.readAll()).object();
  const QString surface = info["surface"].toString();
  if (options_.askToRecover && !quiet_ &&
    QMessageBox::question(this,
      tr("Recover unsaved work?"),
      tr("Follicle did not close cleanly last time. Recover the style it autosaved?")) !=
      QMessageBox::Yes)
  {
    clearRecovery();
    return false;
  }
  OpenRequest request = surfaceRequest(surface);
  request.style = recoveryStylePath();
  if (!openAndWait(request))
  {
    return false;
  }
  const QString original = info["style"].toString();
  session_.setStylePath(original.toStdString());
  session_.setModified(true);
  updateTitle();
  statusBar()->showMessage(tr("Recovered the autosaved style."), 5000);
  return true;
}

void MainWindow::showShortcuts()
{
  auto* box = new QMessageBox(this);
  box->setWindowTitle(tr("Keyboard shortcuts"));
  box->setTextFormat(Qt::RichText);
  box->setText(kShortcuts);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->show();
}

void MainWindow::closeEvent(QCloseEvent* event)
{
  if (!maybeSave())
  {
    event->ignore();
    return;
  }
  clearRecovery();
  event->accept();
}
} // namespace follicle::gui
