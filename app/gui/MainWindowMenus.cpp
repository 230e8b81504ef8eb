// MainWindow's menus, status bar and shortcut list: what each entry is and which of the
// window's functions it calls (the functions live in MainWindow.cpp).
#include "MainWindow.h"

#include "RecentFiles.h"
#include "ToolBox.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QDockWidget>
#include <QKeySequence>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QUndoStack>

#include <chrono>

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
<tr><td><b>M</b></td><td>smooth brush (comb directions towards their mean under the brush)</td></tr>
<tr><td><b>U</b></td><td>puff brush (strands stand up off the skin)</td></tr>
<tr><td><b>X</b></td><td>cut brush (painted length down to the "Cut to" length)</td></tr>
<tr><td><b>L</b></td><td>length brush (painted length times the length factor per stamp)</td></tr>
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
<tr><td><b>Ctrl+Z</b> / <b>Ctrl+Shift+Z</b></td><td>undo / redo a stroke or a parameter change</td></tr>
<tr><td><b>Ctrl+Shift+Y</b></td><td>the Style panel (every parameter of the style)</td></tr>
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
} // namespace

void MainWindow::buildMenus()
{
  buildFileMenu();
  buildEditMenu();
  buildToolsMenu();
  buildViewMenu();
  buildMappingMenu();
  buildHelpMenu();
}

void MainWindow::buildFileMenu()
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
    parametric->addAction(QString(name), this, [this, name] { openParametric(QString(name)); });
  }
  addEntry(file, tr("Load &Animation..."), QKeySequence(), this, &MainWindow::loadAnimationDialog);
  recent_ = new RecentFiles(file->addMenu(tr("&Recent Files")), this);
  connect(recent_, &RecentFiles::chosen, this, &MainWindow::openRecent);
  file->addSeparator();
  addEntry(file, tr("&Save Style"), QKeySequence(QKeySequence::Save), this, &MainWindow::save);
  addEntry(
    file, tr("Save Style &As..."), QKeySequence(tr("Ctrl+Shift+S")), this, &MainWindow::saveAs);
  addEntry(
    file, tr("&Export Strands..."), QKeySequence(tr("Ctrl+E")), this, &MainWindow::exportDialog);
  addEntry(
    file, tr("Save Screens&hot..."), QKeySequence(tr("F12")), this, &MainWindow::screenshotDialog);
  file->addSeparator();
  addEntry(file, tr("&Quit"), QKeySequence(QKeySequence::Quit), this, &QWidget::close);
}

void MainWindow::buildEditMenu()
{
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
}

void MainWindow::buildToolsMenu()
{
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
         BrushKey{ "&Eraser", "E", hair::BrushKind::Eraser },
         BrushKey{ "S&mooth Brush", "M", hair::BrushKind::Smooth },
         BrushKey{ "P&uff Brush", "U", hair::BrushKind::Puff },
         BrushKey{ "Cu&t Brush", "X", hair::BrushKind::Cut },
         BrushKey{ "&Length Brush", "L", hair::BrushKind::Length },
         BrushKey{ "Cu&rl Brush", "R", hair::BrushKind::Curl },
         BrushKey{ "Clump Brush (&K)", "K", hair::BrushKind::Clump },
         BrushKey{ "Stiffness (&Gel) Brush", "G", hair::BrushKind::Stiffness },
         BrushKey{ "T&hickness Brush", "T", hair::BrushKind::Thickness },
         BrushKey{ "&Ageing Brush", "A", hair::BrushKind::Ageing } })
  {
    const hair::BrushKind kind = b.kind;
    addEntry(
      tools, tr(b.name), QKeySequence(b.key), this, [this, kind] { toolBox_->selectBrush(kind); });
  }
  addEntry(tools,
    tr("&Single Strands"),
    QKeySequence("S"),
    this,
    [this] { toolBox_->selectTool(Tool::Strand); });
  addEntry(tools,
    tr("&Navigate"),
    QKeySequence("N"),
    this,
    [this] { toolBox_->selectTool(Tool::Navigate); });
  tools->addSeparator();
  addEntry(tools,
    tr("Smaller Brush"),
    QKeySequence("["),
    this,
    [this] { toolBox_->scaleRadius(1.0 / 1.2); });
  addEntry(
    tools, tr("Larger Brush"), QKeySequence("]"), this, [this] { toolBox_->scaleRadius(1.2); });
}

void MainWindow::buildViewMenu()
{
  QMenu* view = menuBar()->addMenu(tr("&View"));
  auto* shading = new QActionGroup(this);
  QAction* flat = view->addAction(tr("&Flat Strands"));
  QAction* lit = view->addAction(tr("&Kajiya-Kay Strands"));
  QAction* marschner = view->addAction(tr("&Marschner Strands, Self-Shadowed"));
  for (QAction* a : { flat, lit, marschner })
  {
    a->setCheckable(true);
    shading->addAction(a);
  }
  lit->setChecked(true);
  connect(shading,
    &QActionGroup::triggered,
    this,
    [this, lit, marschner](QAction* a)
    {
      const StrandShading chosen = a == marschner ? StrandShading::Marschner
        : a == lit                                ? StrandShading::KajiyaKay
                                                  : StrandShading::Flat;
      view_->scene()->setShading(
        chosen, session_.ready() ? session_.style().appearance : hair::AppearanceParameters{});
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
  if (auto* dock = findChild<QDockWidget*>("style"))
  {
    QAction* show = view->addAction(tr("St&yle Panel"));
    show->setShortcut(QKeySequence(tr("Ctrl+Shift+Y")));
    connect(show,
      &QAction::triggered,
      this,
      [dock]
      {
        dock->show();
        dock->raise();
      });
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
    QKeySequence(tr("Home")),
    this,
    [this]
    {
      view_->resetCamera();
      view_->requestRender();
    });
}

void MainWindow::buildMappingMenu()
{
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
         MappingEntry{ "&Parametric", hair::MappingKind::Parametric },
         MappingEntry{ "&Atlas", hair::MappingKind::Atlas } })
  {
    QAction* a = mapping->addAction(tr(m.name));
    a->setCheckable(true);
    a->setData(static_cast<int>(m.kind));
    mappingGroup_->addAction(a);
    const hair::MappingKind kind = m.kind;
    connect(a, &QAction::triggered, this, [this, kind] { setMapping(kind); });
  }
}

void MainWindow::buildHelpMenu()
{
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

void MainWindow::showShortcuts()
{
  auto* box = new QMessageBox(this);
  box->setWindowTitle(tr("Keyboard shortcuts"));
  box->setTextFormat(Qt::RichText);
  box->setText(kShortcuts);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->show();
}

void MainWindow::buildStatusBar()
{
  // The active tool, on the left where messages do not cover it for long: visible however the
  // toolbox is scrolled.
  toolLabel_ = new QLabel(this);
  toolLabel_->setObjectName("tool-label");
  toolLabel_->setText(toolBox_->toolName());
  statusBar()->addWidget(toolLabel_);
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
  // What the screen got: input to the frame on screen, and frames on screen per second.
  const FrameTiming& timing = view_->timing();
  const double now =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
  const double fps = timing.framesPerSecond(now);
  const std::optional<double> latency = timing.lastLatency();
  fpsLabel_->setText(tr("input to screen %1, %2")
                       .arg(latency ? tr("%1 ms").arg(*latency, 0, 'f', 0) : tr("–"),
                         fps > 0.0 ? tr("%1 fps").arg(fps, 0, 'f', 1) : tr("– fps")));
}
} // namespace follicle::gui
