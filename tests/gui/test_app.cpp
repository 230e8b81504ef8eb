// GUI tests of the styling app: real widgets under Xvfb, real mouse events into the model view.
#include "MainWindow.h"
#include "ModelView.h"
#include "StatisticsPanel.h"
#include "StylePanel.h"
#include "Timeline.h"
#include "ToolBox.h"
#include "vtkHairTiledStrands.h"

#include "hair/growth/Groom.h"
#include "hair/growth/HairGrower.h"
#include "hair/io/StyleIO.h"
#include "hair/style/Style.h"

#include "../support/GroomQueries.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMouseEvent>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <QVTKOpenGLNativeWidget.h>
#include <QWheelEvent>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkXMLPolyDataReader.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <utility>
#include <vector>

using follicle::SurfaceHit;
using follicle::gui::MainWindow;
using follicle::gui::ModelView;

namespace
{
follicle::LoadRequest headWith(const QString& style)
{
  follicle::LoadRequest request;
  request.mesh = FOLLICLE_MESH_DIR "/head.off";
  request.style = style.toStdString();
  return request;
}

const QString kBeard = QStringLiteral(FOLLICLE_DATA_DIR "/styles/full-beard/style.json");

/// Model points across the chin, left to right as the front camera sees them (+Z is right).
std::vector<glm::vec3> chinPath(int points)
{
  std::vector<glm::vec3> path;
  for (int i = 0; i < points; ++i)
  {
    const float t = static_cast<float>(i) / static_cast<float>(points - 1);
    path.emplace_back(-7.0f, 6.6f, -2.2f + 4.4f * t);
  }
  return path;
}

/// Mean unit direction root → tip of the map strands whose roots lie within @p radius of @p at.
glm::vec3 meanDirectionNear(const hair::Groom& groom, const glm::vec3& at, float radius, int* count)
{
  glm::vec3 sum(0.0f);
  int n = 0;
  const int nodes = groom.nodesPerStrand();
  for (std::size_t t = 0; t + 1 < groom.tileCount(); ++t)
  {
    const hair::StrandTile& tile = groom.tile(t);
    for (std::size_t s = 0; s < tile.strandCount(); ++s)
    {
      const glm::vec3 root = tile.nodes[s * nodes];
      if (glm::length(root - at) < radius)
      {
        sum += glm::normalize(tile.nodes[s * nodes + nodes - 1] - root);
        ++n;
      }
    }
  }
  *count = n;
  return n > 0 ? sum / static_cast<float>(n) : sum;
}

/// The action of @p actions whose text, without its '&', is @p text or starts with it and a
/// space ("Undo" for "Undo Placement stroke"); null if none.
QAction* actionNamed(const QList<QAction*>& actions, const QString& text)
{
  for (QAction* a : actions)
  {
    const QString name = QString(a->text()).remove('&');
    if (name == text || name.startsWith(text + ' '))
    {
      return a;
    }
  }
  return nullptr;
}

/// A left click at @p at (in @p widget's coordinates) delivered through @p widget's window, as
/// the window system delivers one: a modal dialog that blocks the window drops it.
void clickThroughWindow(QWidget* widget, const QPoint& at)
{
  QWidget* top = widget->window();
  QTest::mouseClick(top->windowHandle(), Qt::LeftButton, {}, widget->mapTo(top, at));
}

/// Return pressed in @p widget's window, through the window system path (modality applies).
void returnThroughWindow(QWidget* widget)
{
  QTest::keyClick(widget->window()->windowHandle(), Qt::Key_Return);
}

/// Visible top-level dialogs (message boxes, progress dialogs, file dialogs).
QStringList visibleDialogs()
{
  QStringList shown;
  for (QWidget* w : QApplication::topLevelWidgets())
  {
    if (w->isVisible() && qobject_cast<QDialog*>(w))
    {
      shown << QString("%1 '%2'").arg(w->metaObject()->className(), w->windowTitle());
    }
  }
  return shown;
}

/// Closes every visible dialog by hand (reject), to unwind an app that does not answer.
void rejectAllDialogs()
{
  for (QWidget* w : QApplication::topLevelWidgets())
  {
    auto* dialog = qobject_cast<QDialog*>(w);
    if (dialog != nullptr && dialog->isVisible())
    {
      dialog->reject();
    }
  }
}

/**
 * Answers the modal dialogs that appear, one step per dialog, in order, from a timer: a modal
 * dialog runs its own event loop, so the test cannot wait for it in line. A step is offered
 * every visible modal dialog and returns true once it has answered the one it waits for.
 * Past @p deadlineMs the script gives up: it notes the dialogs still up (stuck()) and closes
 * them by hand, so that a test of an app that does not answer fails instead of hanging.
 */
class DialogScript : public QObject
{
public:
  using Step = std::function<bool(QWidget* modal)>;

  explicit DialogScript(std::deque<Step> steps, int deadlineMs = 30000)
    : steps_(std::move(steps))
  {
    clock_.start();
    connect(&timer_, &QTimer::timeout, this, [this, deadlineMs] { tick(deadlineMs); });
    timer_.start(20);
  }
  bool finished() const { return steps_.empty() || !stuck_.isEmpty(); }
  /// The dialogs that were up when the script gave up (empty: it did not).
  QStringList stuck() const { return stuck_; }
  /// Gives up now if dialogs are still up (called by a step that expects them gone).
  void giveUpIfDialogsRemain()
  {
    if (stuck_.isEmpty() && !visibleDialogs().isEmpty())
    {
      stuck_ = visibleDialogs();
      rejectAllDialogs();
    }
  }

private:
  void tick(int deadlineMs)
  {
    if (finished())
    {
      return;
    }
    if (clock_.elapsed() > deadlineMs)
    {
      stuck_ = visibleDialogs();
      stuck_ << QStringLiteral("(waiting for step %1)").arg(step_);
      rejectAllDialogs();
      return;
    }
    for (QWidget* w : QApplication::topLevelWidgets())
    {
      if (w->isVisible() && w->isModal() && steps_.front()(w))
      {
        steps_.pop_front();
        ++step_;
        return;
      }
    }
  }

  std::deque<Step> steps_;
  QStringList stuck_;
  QTimer timer_;
  QElapsedTimer clock_;
  int step_ = 0;
};

/// Answers "Unsaved changes" with a click on Discard.
DialogScript::Step discardChanges()
{
  return [](QWidget* modal)
  {
    auto* box = qobject_cast<QMessageBox*>(modal);
    if (!box || box->windowTitle() != "Unsaved changes")
    {
      return false;
    }
    QAbstractButton* discard = box->button(QMessageBox::Discard);
    clickThroughWindow(discard, discard->rect().center());
    return true;
  };
}

/// Chooses @p path in a file dialog: the name in its line edit, then Return.
DialogScript::Step chooseFile(const QString& path)
{
  return [path](QWidget* modal)
  {
    auto* dialog = qobject_cast<QFileDialog*>(modal);
    if (!dialog)
    {
      return false;
    }
    auto* name = dialog->findChild<QLineEdit*>("fileNameEdit");
    if (!name)
    {
      qWarning("the file dialog has no file name field");
      return false;
    }
    name->setFocus();
    name->setText(path);
    returnThroughWindow(name);
    return true;
  };
}

/// The placement map's density at surface point @p p (through the grower's mapping).
float densityAt(const follicle::StylingSession& session, const glm::vec3& p)
{
  const glm::vec2 uv = session.grower().mapping().map(p);
  const hair::Image& image = session.style().placement.image;
  return image.at(hair::texelIndex(uv.x, image.width()), hair::texelIndex(uv.y, image.height()), 0);
}

/// Mean root-to-tip displacement along @p along of the map strands rooted within @p radius of
/// @p at, relative to @p reference (the same strands' tips before); also the tips that lie on
/// the inner side of the surface at their nearest mesh vertex (its area-weighted normal).
struct TipShift
{
  float along = 0.0f;
  int strands = 0;
  int inside = 0;
};
TipShift tipShift(const follicle::StylingSession& session,
  const hair::Groom& reference,
  const glm::vec3& at,
  float radius,
  const glm::vec3& along)
{
  TipShift shift;
  const hair::Groom& groom = session.groom();
  const hair::TriangleMesh& mesh = session.grower().displayMesh();
  const std::vector<glm::vec3> normals = hair::computeVertexNormals(mesh);
  const int nodes = groom.nodesPerStrand();
  for (std::size_t t = 0; t + 1 < groom.tileCount(); ++t)
  {
    const hair::StrandTile& tile = groom.tile(t);
    const hair::StrandTile& before = reference.tile(t);
    if (tile.strandCount() != before.strandCount())
    {
      continue;
    }
    for (std::size_t s = 0; s < tile.strandCount(); ++s)
    {
      const glm::vec3 root = tile.nodes[s * nodes];
      if (glm::length(root - at) >= radius)
      {
        continue;
      }
      const glm::vec3 tip = tile.nodes[s * nodes + nodes - 1];
      shift.along += glm::dot(tip - before.nodes[s * nodes + nodes - 1], along);
      ++shift.strands;
      std::size_t nearest = 0;
      for (std::size_t v = 1; v < mesh.positions.size(); ++v)
      {
        if (glm::length(mesh.positions[v] - tip) < glm::length(mesh.positions[nearest] - tip))
        {
          nearest = v;
        }
      }
      if (glm::dot(tip - mesh.positions[nearest], normals[nearest]) < 0.0f)
      {
        ++shift.inside;
      }
    }
  }
  if (shift.strands > 0)
  {
    shift.along /= static_cast<float>(shift.strands);
  }
  return shift;
}

float distanceToPath(const glm::vec3& p, const std::vector<glm::vec3>& path)
{
  float best = 1e30f;
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
  {
    const glm::vec3 d = path[i + 1] - path[i];
    const float t =
      glm::clamp(glm::dot(p - path[i], d) / std::max(glm::dot(d, d), 1e-12f), 0.0f, 1.0f);
    best = std::min(best, glm::length(p - (path[i] + t * d)));
  }
  return best;
}
} // namespace

class AppTest : public QObject
{
  Q_OBJECT

public:
  /// The child of appKilledAfterAStrokeIsRecovered: one colour stroke, an autosave into
  /// @p recoveryDir, "autosaved" on stdout, then the event loop until the parent kills it.
  int strokeThenWaitToBeKilled(const QString& recoveryDir)
  {
    recoveryDir_ = recoveryDir;
    open(kBeard);
    paintTheCrashStroke();
    window_->autosave();
    std::fputs("autosaved\n", stdout);
    std::fflush(stdout);
    return QApplication::exec();
  }

private:
  std::unique_ptr<MainWindow> window_;

  /// A new window on @p recoveryDir, as the app starts again after a crash (recovery offered
  /// without asking), shown and quiet.
  static std::unique_ptr<MainWindow> windowAfterCrash(const QString& recoveryDir)
  {
    follicle::gui::WindowOptions options;
    options.recoveryDir = recoveryDir;
    options.askToRecover = false;
    auto window = std::make_unique<MainWindow>(options);
    window->setQuiet(true);
    window->show();
    return window;
  }
  QTemporaryDir recovery_;
  QString recoveryDir_; ///< overrides recovery_ when set
  unsigned long clock_ = 1000;

  void paintTheCrashStroke()
  {
    clock_ = 1000;
    useBrush(hair::BrushKind::Colour, 0.9f, 1.0f);
    drag(chinPath(8), 30);
  }

  MainWindow& open(const QString& style)
  {
    follicle::gui::WindowOptions options;
    options.recoveryDir = recoveryDir_.isEmpty() ? recovery_.path() : recoveryDir_;
    options.askToRecover = false;
    window_ = std::make_unique<MainWindow>(options);
    window_->setQuiet(true);
    window_->resize(1100, 800);
    window_->show();
    if (!QTest::qWaitForWindowExposed(window_.get()))
    {
      qFatal("the window was never exposed");
    }
    const bool ok = window_->openAndWait(headWith(style));
    if (!ok)
    {
      qFatal("cannot open the head: %s", qPrintable(window_->lastError()));
    }
    window_->view()->renderNow();
    return *window_;
  }

  void send(ModelView* view,
    QEvent::Type type,
    const QPointF& at,
    Qt::MouseButton button,
    Qt::MouseButtons buttons,
    unsigned long time)
  {
    QMouseEvent event(type, at, view->mapToGlobal(at.toPoint()), button, buttons, Qt::NoModifier);
    event.setTimestamp(time);
    QApplication::sendEvent(view, &event);
  }

  /// A left-button drag through @p path, @p millisecondsPerStep apart; returns the hits.
  std::vector<glm::vec3> drag(const std::vector<glm::vec3>& path, unsigned long millisecondsPerStep)
  {
    ModelView* view = window_->view();
    std::vector<glm::vec3> hits;
    for (std::size_t i = 0; i < path.size(); ++i)
    {
      // Whole pixels, as the mouse gives them (VTK truncates to pixels).
      const QPointF at = QPointF(view->widgetPositionOf(path[i]).toPoint());
      if (auto hit = view->pickAt(at))
      {
        hits.push_back(hit->position);
      }
      clock_ += millisecondsPerStep;
      if (i == 0)
      {
        send(view, QEvent::MouseMove, at, Qt::NoButton, Qt::NoButton, clock_);
        send(view, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton, clock_);
      }
      else
      {
        send(view, QEvent::MouseMove, at, Qt::NoButton, Qt::LeftButton, clock_);
      }
    }
    const QPointF last = QPointF(view->widgetPositionOf(path.back()).toPoint());
    send(view, QEvent::MouseButtonRelease, last, Qt::LeftButton, Qt::NoButton, clock_ + 1);
    QCoreApplication::processEvents();
    return hits;
  }

  /// Opens @p title in the menu bar and chooses @p entry, with clicks through the windows.
  /// False (with a failure recorded) when the menu or the entry is not there or not enabled.
  bool clickMenu(const QString& title, const QString& entry)
  {
    QMenuBar* bar = window_->menuBar();
    QAction* menuAction = actionNamed(bar->actions(), title);
    if (!menuAction || !menuAction->menu())
    {
      qWarning("no menu %s", qPrintable(title));
      return false;
    }
    QMenu* menu = menuAction->menu();
    // The last menu has closed first. A click on the title the menu bar still takes for the
    // open one closes instead of opening (seen under load right after an entry of that menu):
    // as a person would, click again.
    if (!QTest::qWaitFor([] { return QApplication::activePopupWidget() == nullptr; }, 5000))
    {
      qWarning("a popup is still open before %s", qPrintable(title));
    }
    bool opened = false;
    for (int attempt = 0; attempt < 3 && !opened; ++attempt)
    {
      if (attempt > 0)
      {
        qWarning("clicking %s again", qPrintable(title));
      }
      clickThroughWindow(bar, bar->actionGeometry(menuAction).center());
      opened = QTest::qWaitFor([menu] { return menu->isVisible(); }, 3000);
    }
    if (!opened)
    {
      qWarning("the %s menu did not open", qPrintable(title));
      return false;
    }
    QAction* item = actionNamed(menu->actions(), entry);
    if (!item || !item->isEnabled())
    {
      qWarning("no enabled entry %s in %s", qPrintable(entry), qPrintable(title));
      return false;
    }
    QTest::mouseClick(
      menu->windowHandle(), Qt::LeftButton, {}, menu->actionGeometry(item).center());
    return true;
  }

  void useBrush(hair::BrushKind kind, float radius, float strength)
  {
    hair::BrushSettings s = window_->toolBox()->settings();
    s.kind = kind;
    s.radius = radius;
    s.strength = strength;
    s.falloff = 0.3f;
    window_->toolBox()->setSettings(s);
  }

private slots:
  void cleanup() { window_.reset(); }

  void placementStrokeGrowsOnlyNearTheStroke()
  {
    open({}); // a new, empty style
    QCOMPARE(window_->session().groom().strandCount(), std::size_t(0));
    const float radius = 0.8f;
    useBrush(hair::BrushKind::Placement, radius, 1.0f);
    const std::vector<glm::vec3> hits = drag(chinPath(12), 30);
    QVERIFY(hits.size() >= 10);
    const hair::Groom& groom = window_->session().groom();
    QVERIFY2(groom.strandCount() > 100, qPrintable(QString::number(groom.strandCount())));
    // Every root lies within the brush (plus a texel's reach) of the stroke; none elsewhere.
    float farthest = 0.0f;
    const int nodes = groom.nodesPerStrand();
    for (const hair::StrandTile& tile : groom.tiles())
    {
      for (std::size_t s = 0; s < tile.strandCount(); ++s)
      {
        farthest = std::max(farthest, distanceToPath(tile.nodes[s * nodes], hits));
      }
    }
    QVERIFY2(farthest < radius + 0.35f, qPrintable(QString::number(farthest)));
    QCOMPARE(window_->undoStack()->count(), 1);
  }

  void combDragTurnsStrandsTowardsTheDrag()
  {
    open(kBeard);
    const glm::vec3 centre =
      window_->view()->pickAt(window_->view()->widgetPositionOf({ -7.0f, 6.6f, 0.0f }))->position;
    int before = 0;
    const glm::vec3 d0 = meanDirectionNear(window_->session().groom(), centre, 0.6f, &before);
    QVERIFY(before > 20);
    useBrush(hair::BrushKind::Comb, 1.2f, 1.0f);
    drag(chinPath(12), 20);
    int after = 0;
    const glm::vec3 d1 = meanDirectionNear(window_->session().groom(), centre, 0.6f, &after);
    QCOMPARE(after, before); // combing moves strands, it does not add or remove any
    // The drag ran towards +Z (screen right): the strands turned that way.
    const float turned = d1.z - d0.z;
    QVERIFY2(turned > 0.1f, qPrintable(QString::number(turned)));
  }

  void fasterDragCombsMore()
  {
    open(kBeard);
    const glm::vec3 centre =
      window_->view()->pickAt(window_->view()->widgetPositionOf({ -7.0f, 6.6f, 0.0f }))->position;
    int n = 0;
    const glm::vec3 d0 = meanDirectionNear(window_->session().groom(), centre, 0.6f, &n);
    useBrush(hair::BrushKind::Comb, 1.2f, 0.5f);
    hair::BrushSettings s = window_->toolBox()->settings();
    s.combStrength = 0.3f;
    window_->toolBox()->setSettings(s);
    drag(chinPath(12), 120); // slow
    const float slow = meanDirectionNear(window_->session().groom(), centre, 0.6f, &n).z - d0.z;
    window_->undoStack()->undo();
    const float undone = meanDirectionNear(window_->session().groom(), centre, 0.6f, &n).z - d0.z;
    QCOMPARE(undone, 0.0f);
    drag(chinPath(12), 15); // eight times faster
    const float fast = meanDirectionNear(window_->session().groom(), centre, 0.6f, &n).z - d0.z;
    QVERIFY2(slow > 0.0f && fast > slow * 1.5f,
      qPrintable(QString("slow %1, fast %2").arg(slow).arg(fast)));
  }

  void colourBrushRecoloursOnlyStrandsUnderIt()
  {
    open(kBeard);
    const hair::Groom before = window_->session().groom();
    useBrush(hair::BrushKind::Colour, 0.8f, 1.0f);
    hair::BrushSettings s = window_->toolBox()->settings();
    s.colour = glm::vec3(0.1f, 0.9f, 0.2f);
    window_->toolBox()->setSettings(s);
    const std::vector<glm::vec3> hits = drag(chinPath(10), 30);
    const hair::Groom& after = window_->session().groom();
    QCOMPARE(after.tileCount(), before.tileCount());
    int recoloured = 0;
    int unchangedNear = 0;
    const int nodes = before.nodesPerStrand();
    for (std::size_t t = 0; t < before.tileCount(); ++t)
    {
      const hair::StrandTile& a = before.tile(t);
      const hair::StrandTile& b = after.tile(t);
      QCOMPARE(b.strandCount(), a.strandCount());
      QVERIFY(a.nodes == b.nodes); // recoloured, not moved
      for (std::size_t i = 0; i < a.strandCount(); ++i)
      {
        const float d = distanceToPath(a.nodes[i * nodes], hits);
        if (a.colours[i] != b.colours[i])
        {
          ++recoloured;
          QVERIFY2(d < 0.8f + 0.35f, qPrintable(QString::number(d)));
          QVERIFY(b.colours[i].y > a.colours[i].y); // greener
        }
        else if (d < 0.3f)
        {
          ++unchangedNear;
        }
      }
    }
    QVERIFY2(recoloured > 50, qPrintable(QString::number(recoloured)));
    QCOMPARE(unchangedNear, 0);
  }

  void undoRestoresAndRedoReapplies()
  {
    open(kBeard);
    const hair::Groom original = window_->session().groom();
    const hair::Image originalMap = window_->session().style().placement.image;
    useBrush(hair::BrushKind::Eraser, 1.0f, 1.0f);
    drag(chinPath(10), 30);
    const hair::Groom painted = window_->session().groom();
    const hair::Image paintedMap = window_->session().style().placement.image;
    QVERIFY(!painted.identical(original));
    QVERIFY(painted.strandCount() < original.strandCount());
    window_->undoStack()->undo();
    QVERIFY(window_->session().groom().identical(original));
    QVERIFY(window_->session().style().placement.image == originalMap);
    window_->undoStack()->redo();
    QVERIFY(window_->session().groom().identical(painted));
    QVERIFY(window_->session().style().placement.image == paintedMap);
  }

  void saveThenLoadGivesIdenticalStrands()
  {
    open(kBeard);
    useBrush(hair::BrushKind::Placement, 0.7f, 0.8f);
    drag(chinPath(8), 30);
    const hair::Groom painted = window_->session().groom();
    QTemporaryDir dir;
    const QString path = dir.path() + "/painted.json";
    QVERIFY(window_->saveStyleTo(path));
    QVERIFY(!window_->session().modified());
    QVERIFY(window_->openAndWait(headWith(path)));
    QVERIFY(window_->session().groom().identical(painted));
  }

  void singleStrandIsPlacedAtTheHitPoint()
  {
    open(kBeard);
    window_->toolBox()->selectTool(follicle::gui::Tool::Strand);
    ModelView* view = window_->view();
    const QPointF at =
      QPointF(view->widgetPositionOf({ -6.0f, 12.6f, 2.2f }).toPoint()); // below an eye
    const std::optional<SurfaceHit> hit = view->pickAt(at);
    QVERIFY(hit);
    const std::size_t strandsBefore = window_->session().groom().strandCount();
    clock_ += 100;
    send(view, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton, clock_);
    send(view, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton, clock_ + 5);
    const auto& singles = window_->session().style().singleStrands;
    QCOMPARE(singles.size(), std::size_t(1));
    QVERIFY(glm::length(singles[0].root - hit->position) < 1e-5f);
    QCOMPARE(window_->session().groom().strandCount(), strandsBefore + 1);
    const hair::Groom& groom = window_->session().groom();
    const hair::StrandTile& tile = groom.tile(groom.singleStrandTileIndex());
    QVERIFY(glm::length(tile.nodes[0] - hit->position) < 1e-5f);
    // Clicking its root again selects it; Delete removes it; undo brings it back.
    send(view, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton, clock_ + 50);
    send(view, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton, clock_ + 55);
    QVERIFY(view->selectedStrand().has_value());
    QCOMPARE(view->scene()->highlightedStrand(), std::optional<std::size_t>(0)); // drawn apart
    view->deleteSelectedStrand();
    QCOMPARE(window_->session().style().singleStrands.size(), std::size_t(0));
    QVERIFY(!view->scene()->highlightedStrand().has_value());
    window_->undoStack()->undo();
    QCOMPARE(window_->session().style().singleStrands.size(), std::size_t(1));
  }

  void autosaveRecoversAfterACrash()
  {
    open(kBeard);
    useBrush(hair::BrushKind::Colour, 0.9f, 1.0f);
    drag(chinPath(8), 30);
    window_->autosave();
    const hair::Image colour = window_->session().style().colour.image;
    // A crash: the window goes without its close event, which would remove the recovery file.
    window_.reset();
    const std::unique_ptr<MainWindow> second = windowAfterCrash(recovery_.path());
    QVERIFY(second->offerRecovery());
    QVERIFY(second->session().style().colour.image == colour);
    QVERIFY(second->session().modified());
  }

  void createdMapsAreAutosavedAndRecovered()
  {
    // Issue 15: maps a brush created (curl, thickness) are in the autosave and come back with
    // the scales they set, and the recovered session grows the same strands.
    open(kBeard);
    useBrush(hair::BrushKind::Curl, 0.9f, 1.0f);
    drag(chinPath(8), 30);
    useBrush(hair::BrushKind::Thickness, 0.9f, 1.0f);
    drag(chinPath(8), 30);
    const hair::Style painted = window_->session().style();
    QVERIFY(painted.curlMap.present() && painted.thicknessMap.present());
    const hair::Groom groom = window_->session().groom();
    window_->autosave();
    window_.reset(); // a crash: no close event
    const std::unique_ptr<MainWindow> second = windowAfterCrash(recovery_.path());
    QVERIFY(second->offerRecovery());
    const hair::Style& recovered = second->session().style();
    QVERIFY(recovered.curlMap.image == painted.curlMap.image);
    QVERIFY(recovered.thicknessMap.image == painted.thicknessMap.image);
    QCOMPARE(recovered.growth.maxCurlRadius, painted.growth.maxCurlRadius);
    QCOMPARE(recovered.growth.maxWidth, painted.growth.maxWidth);
    QVERIFY(second->session().groom().identical(groom));
  }

  void appKilledAfterAStrokeIsRecovered()
  {
    // A real crash: another process paints a stroke, autosaves and is killed with SIGKILL (no
    // close event, no destructor); a new window on its recovery folder gets its maps back.
    QTemporaryDir crashRecovery;
    QProcess child;
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child.start(QCoreApplication::applicationFilePath(),
      { QStringLiteral("--stroke-then-wait"), crashRecovery.path() });
    QVERIFY(child.waitForStarted(30000));
    QByteArray output;
    QElapsedTimer waited;
    waited.start();
    while (!output.contains("autosaved") && child.state() == QProcess::Running &&
      waited.elapsed() < 100000)
    {
      child.waitForReadyRead(1000);
      output += child.readAllStandardOutput();
    }
    QVERIFY2(output.contains("autosaved"), output.constData());
    child.kill();
    QVERIFY(child.waitForFinished(30000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);

    // The same stroke here gives the maps the child had painted.
    open(kBeard);
    const hair::Image unpainted = window_->session().style().colour.image;
    paintTheCrashStroke();
    const hair::Image painted = window_->session().style().colour.image;
    QVERIFY(!(painted == unpainted));
    window_.reset();

    const std::unique_ptr<MainWindow> recovered = windowAfterCrash(crashRecovery.path());
    QVERIFY(recovered->offerRecovery());
    QVERIFY(recovered->session().style().colour.image == painted);
    QVERIFY(recovered->session().modified());
  }

  void statisticsPanelFollowsStrokes()
  {
    open(kBeard);
    auto* panel = window_->statisticsPanel();
    panel->refresh(window_->session());
    const std::size_t before = panel->statistics().strands;
    QCOMPARE(before, window_->session().groom().strandCount());
    useBrush(hair::BrushKind::Eraser, 1.0f, 1.0f);
    drag(chinPath(8), 30);
    panel->refresh(window_->session());
    QCOMPARE(panel->statistics().strands, window_->session().groom().strandCount());
    QVERIFY(panel->statistics().strands < before);
    // The panel shows what is inside the surface and the volume, counted exactly: the full
    // beard with surface collision has nothing inside its head.
    const auto* numbers = panel->findChild<QLabel*>("statistics-numbers");
    QVERIFY(numbers != nullptr);
    QVERIFY(numbers->text().contains("nodes inside the surface"));
    QVERIFY(numbers->text().contains("nodes inside the volume"));
    QVERIFY(numbers->text().contains("penetrating nodes"));
    QCOMPARE(panel->statistics().insideSurfaceNodes, std::size_t{ 0 });
    QCOMPARE(panel->statistics().penetratingNodes, std::size_t{ 0 });
    QVERIFY(window_->session().grower().collisionSurface() != nullptr);
  }

  void styleChangeKeepsTheSurfaceAndItsDistanceField()
  {
    open(kBeard);
    const auto collision = window_->session().grower().collisionSurface();
    QVERIFY(collision != nullptr);
    // Another style on the same head: neither prepared nor given a distance field again.
    QVERIFY(window_->openAndWait(
      headWith(QStringLiteral(FOLLICLE_DATA_DIR "/styles/swept-beard/style.json"))));
    QCOMPARE(window_->session().grower().collisionSurface().get(), collision.get());
    QCOMPARE(window_->session().surface().collision.get(), collision.get());
    // A new style and a rebuilt grower (a mapping change) keep it too.
    window_->session().setStyle(hair::makeEmptyStyle(64));
    QCOMPARE(window_->session().grower().collisionSurface().get(), collision.get());
    window_->session().rebuild();
    QCOMPARE(window_->session().grower().collisionSurface().get(), collision.get());
  }

  void heatMapViewShowsDistortion()
  {
    open(kBeard);
    follicle::SessionScene* scene = window_->view()->scene();
    const int propsBefore = window_->view()->renderer()->GetViewProps()->GetNumberOfItems();
    scene->setSurfaceLayer(follicle::SurfaceLayer::AreaDistortion, window_->session());
    // The heat-map surface and its legend join the scene; picking still hits the surface.
    QCOMPARE(window_->view()->renderer()->GetViewProps()->GetNumberOfItems(), propsBefore + 2);
    window_->view()->renderNow();
    QVERIFY(window_->view()->pickAt(window_->view()->widgetPositionOf({ -7.0f, 6.6f, 0.0f })));
    scene->setSurfaceLayer(follicle::SurfaceLayer::Skin, window_->session());
    QCOMPARE(window_->view()->renderer()->GetViewProps()->GetNumberOfItems(), propsBefore);
  }

  void marschnerShadowsTheSkinUnderTheBeard()
  {
    open(kBeard);
    follicle::SessionScene* scene = window_->view()->scene();
    vtkActor* skin = scene->surfaceActor();
    hair::AppearanceParameters appearance = window_->session().style().appearance;
    scene->setShading(follicle::StrandShading::Marschner, appearance);
    window_->view()->renderNow();
    // The skin's vertices carry the hair's shadow: the bare scalp lit, the chin under the beard
    // darker than the skin's own colour.
    QVERIFY(skin->GetMapper()->GetScalarVisibility());
    vtkDataArray* colours = skin->GetMapper()->GetInput()->GetPointData()->GetScalars();
    QVERIFY(colours != nullptr);
    QCOMPARE(QString(colours->GetName()), QStringLiteral("SkinUnderHair"));
    double range[2];
    colours->GetRange(range, 0);
    QVERIFY(range[1] - range[0] > 20.0);
    // Without shadows (or in Kajiya-Kay) the skin is its plain colour again.
    appearance.shadows = false;
    scene->setShading(follicle::StrandShading::Marschner, appearance);
    window_->view()->renderNow();
    QVERIFY(!skin->GetMapper()->GetScalarVisibility());
    appearance.shadows = true;
    scene->setShading(follicle::StrandShading::Marschner, appearance);
    window_->view()->renderNow();
    QVERIFY(skin->GetMapper()->GetScalarVisibility());
    scene->setShading(follicle::StrandShading::KajiyaKay, appearance);
    window_->view()->renderNow();
    QVERIFY(!skin->GetMapper()->GetScalarVisibility());
  }

  /// How many pixels of the named map preview are light (chart borders over an empty map).
  int lightPreviewPixels(const char* name)
  {
    const auto* label = window_->findChild<QLabel*>(name);
    if (label == nullptr)
    {
      return -1;
    }
    const QImage image = label->pixmap(Qt::ReturnByValue).toImage();
    int light = 0;
    for (int y = 0; y < image.height(); ++y)
    {
      for (int x = 0; x < image.width(); ++x)
      {
        light += qGray(image.pixel(x, y)) > 128 ? 1 : 0;
      }
    }
    return light;
  }

  void chooseMapping(const QString& text)
  {
    for (QAction* action : window_->findChildren<QAction*>())
    {
      if (action->text() == text)
      {
        action->trigger();
        QCoreApplication::processEvents();
        return;
      }
    }
    QFAIL(qPrintable("no menu entry " + text));
  }

  void atlasMappingShowsItsChartsAndIsMadeOnce()
  {
    open({}); // empty maps: a black placement preview
    QCOMPARE(lightPreviewPixels("preview-placement"), 0);
    chooseMapping(QStringLiteral("&Atlas"));
    const follicle::StylingSession& session = window_->session();
    QCOMPARE(session.style().mapping.kind, hair::MappingKind::Atlas);
    QVERIFY(session.style().atlas != nullptr);
    QCOMPARE(session.surface().atlas, session.style().atlas); // cached with the surface
    QVERIFY(session.style().atlas->charts > 1);
    // The previews draw the chart borders over the maps.
    QVERIFY(lightPreviewPixels("preview-placement") > 100);
    QVERIFY(lightPreviewPixels("preview-colour") > 100);
    // Away and back: the same atlas, not made again.
    const std::shared_ptr<const hair::Atlas> first = session.style().atlas;
    chooseMapping(QStringLiteral("&Cylindrical"));
    QCOMPARE(lightPreviewPixels("preview-placement"), 0);
    chooseMapping(QStringLiteral("&Atlas"));
    QCOMPARE(session.style().atlas, first);
    QVERIFY(!session.grower().atlasComputed());
  }

  void badStyleKeepsTheSession()
  {
    open(kBeard);
    useBrush(hair::BrushKind::Placement, 0.7f, 0.8f);
    drag(chinPath(6), 30);
    const hair::Groom painted = window_->session().groom();
    QTemporaryDir dir;
    QFile bad(dir.path() + "/bad.json");
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("{ \"version\": 1, \"maps\": ");
    bad.close();
    QVERIFY(!window_->openAndWait(headWith(bad.fileName())));
    QVERIFY(window_->lastError().contains("bad.json"));
    QVERIFY(window_->session().groom().identical(painted));
    QCOMPARE(window_->undoStack()->count(), 1);
    window_->undoStack()->undo(); // the history survived the failed load
    QVERIFY(!window_->session().groom().identical(painted));
  }
  void fileOpenOfABadFileLeavesAnAnsweringApp()
  {
    // Issue 13: File > Open of a file that is not a style froze the app (its error box under
    // the progress dialog). With dialogs on (not quiet), every answer given through the
    // windows as the window system gives it, so a blocking modal dialog would drop it.
    open(kBeard);
    window_->setQuiet(false);
    const hair::Groom original = window_->session().groom();
    useBrush(hair::BrushKind::Placement, 0.7f, 0.8f);
    drag(chinPath(6), 30);
    const hair::Groom painted = window_->session().groom();
    QVERIFY(!painted.identical(original));
    const QString title = window_->windowTitle();
    const std::string surface = window_->session().surface().source;
    QTemporaryDir dir;
    QFile notAStyle(dir.path() + "/not-a-style.json");
    QVERIFY(notAStyle.open(QIODevice::WriteOnly));
    notAStyle.write("{ \"name\": \"a JSON file, not a style\" }\n");
    notAStyle.close();
    const QString corruptMap =
      QStringLiteral(FOLLICLE_TEST_DIR "/bad_inputs/maps/corrupt_png/style.json");
    struct Case
    {
      QString file;
      QString named; ///< what the message must name
    };
    for (const Case& c : { Case{ "/etc/passwd", "/etc/passwd" },
           Case{ notAStyle.fileName(), notAStyle.fileName() },
           Case{ corruptMap, "placement.png" } })
    {
      QString message;
      QStringList dialogsUnderTheMessage;
      QElapsedTimer messageShown;
      std::unique_ptr<DialogScript> script;
      script = std::make_unique<DialogScript>(std::deque<DialogScript::Step>{ discardChanges(),
        chooseFile(c.file),
        [&](QWidget* modal)
        {
          auto* box = qobject_cast<QMessageBox*>(modal);
          if (!box || box->windowTitle() != "Cannot open")
          {
            return false;
          }
          // Longer than the progress dialog's minimum duration (400 ms): a progress dialog
          // still alive would be on screen by now.
          if (!messageShown.isValid())
          {
            messageShown.start();
          }
          if (messageShown.elapsed() < 800)
          {
            return false;
          }
          message = box->text();
          dialogsUnderTheMessage = visibleDialogs();
          returnThroughWindow(box);
          // Answered, the message must go; if it does not, the script gives up (the app is
          // unwound by hand) and the test fails below instead of hanging in the message.
          QTimer::singleShot(3000, script.get(), [&script] { script->giveUpIfDialogsRemain(); });
          return true;
        } });
      QVERIFY(clickMenu("File", "Open Style..."));
      QTRY_VERIFY_WITH_TIMEOUT(script->finished(), 60000);
      QVERIFY2(script->stuck().isEmpty(),
        qPrintable("the app did not answer: " + script->stuck().join(", ")));
      // The message was answered: no dialog is left, nothing modal blocks the window.
      QTRY_VERIFY2_WITH_TIMEOUT(
        visibleDialogs().isEmpty(), qPrintable(visibleDialogs().join(", ")), 5000);
      QVERIFY(QApplication::activeModalWidget() == nullptr);
      QCOMPARE(dialogsUnderTheMessage,
        QStringList{ "QMessageBox 'Cannot open'" }); // the progress dialog had gone first
      QVERIFY2(message.contains(c.named), qPrintable(message));
      QCOMPARE(window_->lastError(), message);
      // The session is as it was: strands, style, surface, title, history.
      QVERIFY(window_->session().groom().identical(painted));
      QCOMPARE(QString::fromStdString(window_->session().stylePath().string()), kBeard);
      QCOMPARE(window_->session().surface().source, surface);
      QVERIFY(window_->session().modified());
      QCOMPARE(window_->windowTitle(), title);
      QCOMPARE(window_->undoStack()->count(), 1);
      // And the app answers: Edit > Undo and Redo, clicked, undo and redo the stroke.
      QVERIFY(clickMenu("Edit", "Undo"));
      QTRY_VERIFY(window_->session().groom().identical(original));
      QVERIFY(clickMenu("Edit", "Redo"));
      QTRY_VERIFY(window_->session().groom().identical(painted));
    }
  }

  void exportWritesWhatTheCliExports()
  {
    // File > Export writes with the strand writer of `follicle-cli stats --export`: the same
    // file, array for array, for the same mesh and style.
    const QString eyebrows = QStringLiteral(FOLLICLE_DATA_DIR "/styles/eyebrows/style.json");
    open(eyebrows); // quiet: a failed export fails the test instead of waiting in a message
    QTemporaryDir dir;
    const QString cliFile = dir.path() + "/cli.vtp";
    QProcess cli;
    cli.start(QStringLiteral(FOLLICLE_CLI),
      { "stats",
        "--mesh",
        QStringLiteral(FOLLICLE_MESH_DIR "/head.off"),
        "--style",
        eyebrows,
        "--export",
        cliFile,
        "--quiet" });
    QVERIFY(cli.waitForFinished(120000));
    QCOMPARE(cli.exitCode(), 0);
    // Through the dialog, with a name without extension: the chosen filter's (.vtp) is added.
    DialogScript script({ chooseFile(dir.path() + "/app") });
    QVERIFY(clickMenu("File", "Export Strands..."));
    QTRY_VERIFY_WITH_TIMEOUT(script.finished(), 30000);
    QVERIFY2(script.stuck().isEmpty(), qPrintable(script.stuck().join(", ")));
    QTRY_VERIFY2(QFileInfo::exists(dir.path() + "/app.vtp"), qPrintable(window_->lastError()));

    vtkNew<vtkXMLPolyDataReader> appReader;
    appReader->SetFileName(qPrintable(dir.path() + "/app.vtp"));
    appReader->Update();
    vtkNew<vtkXMLPolyDataReader> cliReader;
    cliReader->SetFileName(qPrintable(cliFile));
    cliReader->Update();
    vtkPolyData* app = appReader->GetOutput();
    vtkPolyData* expected = cliReader->GetOutput();
    const auto strands = static_cast<vtkIdType>(window_->session().groom().strandCount());
    QVERIFY(strands > 1000);
    QCOMPARE(app->GetNumberOfCells(), strands);
    QCOMPARE(expected->GetNumberOfCells(), strands);
    QCOMPARE(app->GetNumberOfPoints(), expected->GetNumberOfPoints());
    for (vtkIdType i = 0; i < app->GetNumberOfPoints(); ++i)
    {
      double a[3];
      double b[3];
      app->GetPoint(i, a);
      expected->GetPoint(i, b);
      QVERIFY(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]);
    }
    for (const char* name : { "Length", "Texel", "StrandColour", "RootUV" })
    {
      QVERIFY2(app->GetCellData()->GetArray(name), name);
    }
    QVERIFY(app->GetPointData()->GetArray("Width"));
    const auto sameArrays = [](vtkFieldData* got, vtkFieldData* want)
    {
      QCOMPARE(got->GetNumberOfArrays(), want->GetNumberOfArrays());
      for (int k = 0; k < want->GetNumberOfArrays(); ++k)
      {
        vtkDataArray* w = want->GetArray(k);
        vtkDataArray* g = got->GetArray(w->GetName());
        QVERIFY2(g, w->GetName());
        QCOMPARE(g->GetDataType(), w->GetDataType());
        QCOMPARE(g->GetNumberOfComponents(), w->GetNumberOfComponents());
        QCOMPARE(g->GetNumberOfTuples(), w->GetNumberOfTuples());
        for (vtkIdType t = 0; t < w->GetNumberOfTuples(); ++t)
        {
          for (int c = 0; c < w->GetNumberOfComponents(); ++c)
          {
            const double x = g->GetComponent(t, c);
            const double y = w->GetComponent(t, c);
            if (x != y && !(std::isnan(x) && std::isnan(y))) // NaN: a single strand's root UV
            {
              QFAIL(qPrintable(QString("%1[%2][%3] differs").arg(w->GetName()).arg(t).arg(c)));
            }
          }
        }
      }
    };
    sameArrays(app->GetPointData(), expected->GetPointData());
    sameArrays(app->GetCellData(), expected->GetCellData());
  }

  void fastStrokePaintsAContinuousBand()
  {
    // Issue 13: a 0.1 s stroke was one stamp per mouse event, blobs with gaps between. Here the
    // whole stroke is two events 4.4 units (5.5 radii) apart, 0.1 s: the map is painted all the
    // way along the path between them.
    open({});
    const float radius = 0.8f;
    useBrush(hair::BrushKind::Placement, radius, 1.0f);
    const std::vector<glm::vec3> ends = chinPath(2);
    drag(ends, 100);
    QCOMPARE(window_->undoStack()->count(), 1);
    ModelView* view = window_->view();
    const QPointF a = view->widgetPositionOf(ends.front());
    const QPointF b = view->widgetPositionOf(ends.back());
    int picked = 0;
    int unpainted = 0;
    QString gaps;
    for (int i = 0; i <= 60; ++i)
    {
      const double t = i / 60.0;
      const std::optional<SurfaceHit> hit = view->pickAt(a + t * (b - a));
      if (!hit)
      {
        continue;
      }
      ++picked;
      const float density = densityAt(window_->session(), hit->position);
      if (density < 0.5f)
      {
        ++unpainted;
        gaps += QString(" %1:%2").arg(t, 0, 'f', 2).arg(density, 0, 'f', 2);
      }
    }
    QVERIFY(picked > 50);
    QVERIFY2(unpainted == 0, qPrintable("gaps along the path:" + gaps));
    // And the band is a band: the map is unpainted a few radii off the path.
    const std::optional<SurfaceHit> off =
      view->pickAt(view->widgetPositionOf(ends.front() + glm::vec3(0.0f, 3.0f * radius, 2.2f)));
    QVERIFY(off);
    QCOMPARE(densityAt(window_->session(), off->position), 0.0f);
  }

  void slowThenFastCombLaysTipsAlongTheStroke()
  {
    // A slow comb stroke left to right across the chin (screen +X, the head's +Z), then a fast
    // one: the tips under it move along the stroke, more after the fast one (strokes
    // accumulate, none un-combs), and stay on the skin's outer side.
    open(kBeard);
    const glm::vec3 centre =
      window_->view()->pickAt(window_->view()->widgetPositionOf({ -7.0f, 6.6f, 0.0f }))->position;
    const hair::Groom original = window_->session().groom();
    const glm::vec3 along(0.0f, 0.0f, 1.0f);
    const TipShift before = tipShift(window_->session(), original, centre, 0.6f, along);
    useBrush(hair::BrushKind::Comb, 1.2f, 0.5f);
    hair::BrushSettings s = window_->toolBox()->settings();
    s.combStrength = 0.3f;
    window_->toolBox()->setSettings(s);
    drag(chinPath(12), 120); // slow: 1.3 s
    const TipShift slow = tipShift(window_->session(), original, centre, 0.6f, along);
    drag(chinPath(12), 10); // fast: 0.11 s
    const TipShift fast = tipShift(window_->session(), original, centre, 0.6f, along);
    QVERIFY(slow.strands > 20);
    QCOMPARE(fast.strands, slow.strands);
    QCOMPARE(window_->session().groom().strandCount(), original.strandCount()); // none added
    const QString report = QString("slow %1, then fast %2 (inside: before %3, slow %4, fast %5)")
                             .arg(slow.along)
                             .arg(fast.along)
                             .arg(before.inside)
                             .arg(slow.inside)
                             .arg(fast.inside);
    qInfo("%s", qPrintable(report));
    QVERIFY2(slow.along > 0.05f, qPrintable(report));
    QVERIFY2(fast.along > slow.along + 0.05f, qPrintable(report));
    QVERIFY2(before.inside == 0 && slow.inside == 0 && fast.inside == 0, qPrintable(report));
    QCOMPARE(window_->undoStack()->count(), 2);
  }

  void mirroredStrokePaintsAMirroredMap()
  {
    // A placement stroke on the right of the chin with the mirror on (left / right of the
    // mapping's front): the same texels are painted on the left, column x as column W-1-x
    // (the cylindrical mapping's u = 0.5 faces the front).
    open({});
    useBrush(hair::BrushKind::Placement, 0.7f, 1.0f);
    window_->toolBox()->setMirror(follicle::MirrorMode::Mapping);
    QCOMPARE(window_->session().mirror(), follicle::MirrorMode::Mapping);
    std::vector<glm::vec3> path;
    for (int i = 0; i < 8; ++i)
    {
      path.emplace_back(
        -7.0f, 6.0f + 0.3f * static_cast<float>(i), 1.2f + 0.25f * static_cast<float>(i));
    }
    drag(path, 30);
    const hair::Image& map = window_->session().style().placement.image;
    const int w = map.width();
    int right = 0;
    int left = 0;
    int matched = 0;
    for (int y = 0; y < map.height(); ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        const bool here = map.at(x, y, 0) > 0.5f;
        const bool there = map.at(w - 1 - x, y, 0) > 0.5f;
        if (here)
        {
          (x < w / 2 ? left : right) += 1;
          matched += there ? 1 : 0;
        }
      }
    }
    const QString report =
      QString("left %1, right %2, mirrored %3").arg(left).arg(right).arg(matched);
    qInfo("%s", qPrintable(report));
    QVERIFY2(left > 20 && right > 20, qPrintable(report));
    // The head is not exactly symmetric and the image is placed on its surface: nearly all.
    QVERIFY2(matched >= 0.85 * (left + right), qPrintable(report));
    QVERIFY2(std::abs(left - right) <= 0.15 * (left + right), qPrintable(report));

    // Without the mirror the same stroke paints one side only.
    window_->undoStack()->undo();
    window_->toolBox()->setMirror(follicle::MirrorMode::Off);
    drag(path, 30);
    int painted[2] = { 0, 0 };
    for (int y = 0; y < map.height(); ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        painted[x < w / 2 ? 0 : 1] += map.at(x, y, 0) > 0.5f ? 1 : 0;
      }
    }
    QVERIFY2((painted[0] == 0) != (painted[1] == 0),
      qPrintable(QString("%1 %2").arg(painted[0]).arg(painted[1])));
  }

  /// Scrolling the Style panel with the wheel edits nothing: a field takes wheel steps only once
  /// it has the focus (Qt's spin boxes take them under the cursor).
  void wheelOverAStylePanelFieldEditsNothing()
  {
    open(kBeard);
    const auto wheelOver = [](QWidget* widget)
    {
      const QPoint centre(widget->width() / 2, widget->height() / 2);
      QWheelEvent wheel(QPointF(centre),
        QPointF(widget->mapToGlobal(centre)),
        QPoint(),
        QPoint(0, 120),
        Qt::NoButton,
        Qt::NoModifier,
        Qt::NoScrollPhase,
        false);
      QApplication::sendEvent(widget, &wheel);
    };
    // The same wheel event steps a plain spin box here: the event itself works.
    QDoubleSpinBox plain;
    plain.setRange(0.0, 10.0);
    plain.setValue(1.0);
    wheelOver(&plain);
    QVERIFY(plain.value() != 1.0);

    auto* box = window_->stylePanel()->findChild<QDoubleSpinBox*>("growth.max_length");
    QVERIFY(box);
    box->clearFocus();
    const double before = box->value();
    wheelOver(box);
    QCOMPARE(box->value(), before);
    QCOMPARE(window_->undoStack()->count(), 0);
  }

  void stylePanelMaxLengthRegrowsAndUndoes()
  {
    open(kBeard);
    const hair::Groom original = window_->session().groom();
    const float maxLength = window_->session().style().growth.maxLength;
    auto* box = window_->stylePanel()->findChild<QDoubleSpinBox*>("growth.max_length");
    QVERIFY(box);
    QCOMPARE(box->value(), static_cast<double>(maxLength));
    // Typed as a person would: select the field's text, type, Return.
    QTest::mouseClick(box->findChild<QLineEdit*>(), Qt::LeftButton);
    box->selectAll();
    QTest::keyClicks(box, "4.5");
    QCOMPARE(window_->session().style().growth.maxLength, maxLength); // not per keystroke
    QTest::keyClick(box, Qt::Key_Return);
    QTRY_COMPARE(window_->session().style().growth.maxLength, 4.5f);
    const hair::Groom longer = window_->session().groom();
    QVERIFY(!longer.identical(original));
    QCOMPARE(longer.strandCount(), original.strandCount());
    float before = 0.0f;
    float after = 0.0f;
    for (std::size_t t = 0; t + 1 < original.tileCount(); ++t)
    {
      for (float l : original.tile(t).lengths)
      {
        before = std::max(before, l);
      }
      for (float l : longer.tile(t).lengths)
      {
        after = std::max(after, l);
      }
    }
    QVERIFY2(after > before * 1.3f, qPrintable(QString("%1 -> %2").arg(before).arg(after)));
    QCOMPARE(window_->undoStack()->count(), 1);
    window_->undoStack()->undo();
    QVERIFY(window_->session().groom().identical(original));
    QCOMPARE(window_->session().style().growth.maxLength, maxLength);
    QCOMPARE(box->value(), static_cast<double>(maxLength)); // the panel follows the undo
    window_->undoStack()->redo();
    QVERIFY(window_->session().groom().identical(longer));

    // A new mapping (a new grower) from the panel's list, by keyboard: undone bit for bit.
    auto* mapping = window_->stylePanel()->findChild<QComboBox*>("mapping.kind");
    QVERIFY(mapping);
    QCOMPARE(mapping->currentIndex(), 0); // cylindrical
    QTest::keyClick(mapping, Qt::Key_Down);
    QCOMPARE(window_->session().style().mapping.kind, hair::MappingKind::Spherical);
    QCOMPARE(window_->undoStack()->count(), 2);
    QVERIFY(!window_->session().groom().identical(longer));
    window_->undoStack()->undo();
    QCOMPARE(window_->session().style().mapping.kind, hair::MappingKind::Cylindrical);
    QCOMPARE(mapping->currentIndex(), 0);
    QVERIFY(window_->session().groom().identical(longer));

    // A value the format refuses is refused with its message; nothing changes.
    auto* stiffness = window_->stylePanel()->findChild<QDoubleSpinBox*>("growth.stiffness");
    QVERIFY(stiffness);
    const double oldStiffness = stiffness->value();
    stiffness->setValue(0.0);
    auto* message = window_->stylePanel()->findChild<QLabel*>("style-message");
    QVERIFY(message);
    QVERIFY2(message->text().contains("growth.stiffness"), qPrintable(message->text()));
    QCOMPARE(stiffness->value(), oldStiffness);
    QCOMPARE(window_->undoStack()->count(), 2); // nothing pushed: the mapping still redoes
    QCOMPARE(window_->undoStack()->index(), 1);
    QVERIFY(window_->session().groom().identical(longer));
  }

  void playTogglesToPauseAndGrows()
  {
    // The beard does not grow with time (max_growth_rate 0): the Style panel makes it grow,
    // then Play plays and reads Pause.
    open(kBeard);
    auto* rate = window_->stylePanel()->findChild<QDoubleSpinBox*>("growth.max_growth_rate");
    QVERIFY(rate);
    rate->setValue(0.5);
    QCOMPARE(window_->session().style().growth.maxGrowthRate, 0.5f);
    QPushButton* play = window_->toolBox()->playButton();
    QCOMPARE(play->text(), QString("Play"));
    QTest::mouseClick(play, Qt::LeftButton);
    QCOMPARE(play->text(), QString("Pause"));
    QTRY_VERIFY(window_->session().style().growth.time > 0.0f);
    QTest::mouseClick(play, Qt::LeftButton);
    QCOMPARE(play->text(), QString("Play"));
  }

  void statusBarShowsTheToolAndBrushesFollowTheModel()
  {
    open(kBeard);
    auto* label = window_->statusBar()->findChild<QLabel*>("tool-label");
    QVERIFY(label);
    window_->toolBox()->selectBrush(hair::BrushKind::Comb);
    QVERIFY2(label->text().contains("Comb"), qPrintable(label->text()));
    window_->toolBox()->selectTool(follicle::gui::Tool::Navigate);
    QVERIFY2(label->text().contains("Navigate"), qPrintable(label->text()));
    window_->toolBox()->selectBrush(hair::BrushKind::Placement);
    // The default radius is relative to the model: the same fraction of the bunny's size as of
    // the head's (issue 13: 0.8 units on both, whatever the model's size).
    const float head = window_->session().brushSettings().radius;
    const float headSize = window_->session().surfaceSize();
    QVERIFY(clickMenu("Tools", "Larger Brush"));
    QCOMPARE(window_->session().brushSettings().radius, head * 1.2f);
    follicle::LoadRequest bunny;
    bunny.mesh = FOLLICLE_MESH_DIR "/bunny00.off";
    QVERIFY2(window_->openAndWait(bunny), qPrintable(window_->lastError()));
    const float bunnySize = window_->session().surfaceSize();
    QVERIFY2(bunnySize < 0.2f * headSize,
      qPrintable(QString("bunny %1, head %2").arg(bunnySize).arg(headSize)));
    const float radius = window_->session().brushSettings().radius;
    QVERIFY2(std::abs(radius / bunnySize - 1.2f * head / headSize) < 1e-4f,
      qPrintable(QString("radius %1 on the bunny (size %2)").arg(radius).arg(bunnySize)));
  }

  void screenSizedBrushKeepsItsSizeOnScreen()
  {
    // A brush of 40 pixels: its object radius at a press spans 40 pixels on screen, measured by
    // projecting the hit and a point one radius to the camera's right; zoomed in twice as
    // close, the object radius halves. A stroke paints with the radius taken at its press.
    open(kBeard);
    ModelView* view = window_->view();
    follicle::gui::BrushSize size;
    size.mode = follicle::gui::BrushSize::Mode::Screen;
    size.pixels = 40.0;
    window_->toolBox()->setBrushSize(size);
    QCOMPARE(view->brushSize().mode, follicle::gui::BrushSize::Mode::Screen);
    const glm::vec3 chin(-7.0f, 6.6f, 0.0f);
    const auto onScreen = [view](const SurfaceHit& hit, float radius)
    {
      double up[3];
      double direction[3];
      view->renderer()->GetActiveCamera()->GetViewUp(up);
      view->renderer()->GetActiveCamera()->GetDirectionOfProjection(direction);
      const glm::vec3 right = glm::normalize(glm::cross(
        glm::vec3(direction[0], direction[1], direction[2]), glm::vec3(up[0], up[1], up[2])));
      const QPointF a = view->widgetPositionOf(hit.position);
      const QPointF b = view->widgetPositionOf(hit.position + radius * right);
      return std::hypot(b.x() - a.x(), b.y() - a.y()) * view->devicePixelRatioF();
    };
    const std::optional<SurfaceHit> hit = view->pickAt(view->widgetPositionOf(chin));
    QVERIFY(hit);
    const float radius = view->radiusAt(*hit);
    QVERIFY2(std::abs(onScreen(*hit, radius) - 40.0) < 2.0,
      qPrintable(QString("%1 px").arg(onScreen(*hit, radius))));
    view->renderer()->GetActiveCamera()->Dolly(2.0);
    view->renderer()->ResetCameraClippingRange();
    view->renderNow();
    const std::optional<SurfaceHit> closer = view->pickAt(view->widgetPositionOf(chin));
    QVERIFY(closer);
    const float closerRadius = view->radiusAt(*closer);
    QVERIFY2(std::abs(onScreen(*closer, closerRadius) - 40.0) < 2.0,
      qPrintable(QString("%1 px").arg(onScreen(*closer, closerRadius))));
    QVERIFY2(closerRadius < 0.6f * radius,
      qPrintable(QString("%1 then %2").arg(radius).arg(closerRadius)));
    useBrush(hair::BrushKind::Colour, 0.8f, 1.0f); // radius given in units: back to the model
    QCOMPARE(view->brushSize().mode, follicle::gui::BrushSize::Mode::Model);
    window_->toolBox()->setBrushSize(size);
    drag({ chin, chin + glm::vec3(0.0f, 0.0f, 0.5f) }, 30);
    QVERIFY2(
      std::abs(window_->session().brushSettings().radius - closerRadius) < 0.02f * closerRadius,
      qPrintable(QString("%1, expected %2")
                   .arg(window_->session().brushSettings().radius)
                   .arg(closerRadius)));
  }

  void cameraDragDrawsThePreviewThenTheGroom()
  {
    // A right-button drag rotates the camera: on a groom above the preview threshold (the beard,
    // 107k strands) the frames drawn while it lasts are the preview, and the full groom is
    // drawn once it ends.
    open(kBeard);
    ModelView* view = window_->view();
    QVERIFY(window_->session().groom().strandCount() > 100000);
    double before[3];
    view->renderer()->GetActiveCamera()->GetPosition(before);
    const std::uint64_t previews = view->previewFramesShown();
    const QPointF start(view->width() / 2.0, view->height() / 2.0);
    clock_ += 100;
    send(view, QEvent::MouseMove, start, Qt::NoButton, Qt::NoButton, clock_);
    send(view, QEvent::MouseButtonPress, start, Qt::RightButton, Qt::RightButton, clock_);
    for (int i = 1; i <= 8; ++i)
    {
      clock_ += 40;
      send(view,
        QEvent::MouseMove,
        start + QPointF(15.0 * i, 0.0),
        Qt::NoButton,
        Qt::RightButton,
        clock_);
      QTest::qWait(40);
    }
    QTRY_VERIFY(view->previewFramesShown() > previews);
    QVERIFY(view->scene()->strands()->GetPreview());
    const std::uint64_t framesBeforeRelease = view->framesShown();
    send(view,
      QEvent::MouseButtonRelease,
      start + QPointF(120.0, 0.0),
      Qt::RightButton,
      Qt::NoButton,
      clock_ + 5);
    QVERIFY(!view->scene()->strands()->GetPreview());
    QTRY_VERIFY(view->framesShown() > framesBeforeRelease);
    double after[3];
    view->renderer()->GetActiveCamera()->GetPosition(after);
    QVERIFY(glm::length(
              glm::dvec3(after[0] - before[0], after[1] - before[1], after[2] - before[2])) > 1.0);
  }

  /// Falloff-weighted spread (mean squared distance from the weighted mean) of the comb
  /// map's vectors within @p radius of @p at on the surface.
  double combSpreadNear(const glm::vec3& at, float radius)
  {
    const follicle::StylingSession& session = window_->session();
    const hair::Image& comb = session.style().comb.image;
    const hair::BrushFootprint fp =
      session.brush().footprint(comb.width(), comb.height(), at, radius, 0.5f);
    glm::dvec3 mean(0.0);
    double weights = 0.0;
    std::vector<glm::dvec3> values;
    for (const hair::TexelWeight& tw : fp.texels)
    {
      const int x = static_cast<int>(tw.texel % static_cast<std::uint32_t>(comb.width()));
      const int y = static_cast<int>(tw.texel / static_cast<std::uint32_t>(comb.width()));
      values.emplace_back(comb.at(x, y, 0), comb.at(x, y, 1), comb.at(x, y, 2));
      mean += static_cast<double>(tw.weight) * values.back();
      weights += tw.weight;
    }
    if (!(weights > 0.0))
    {
      return -1.0;
    }
    mean /= weights;
    double spread = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      spread +=
        static_cast<double>(fp.texels[i].weight) * glm::dot(values[i] - mean, values[i] - mean);
    }
    return spread / weights;
  }

  /// Mean height of the map strands' tips above the skin (along @p normal, from their roots)
  /// for roots within @p radius of @p at; @p count: how many.
  static double meanTipHeight(const hair::Groom& groom,
    const glm::vec3& at,
    const glm::vec3& normal,
    float radius,
    int* count)
  {
    double sum = 0.0;
    int n = 0;
    const int nodes = groom.nodesPerStrand();
    for (std::size_t t = 0; t + 1 < groom.tileCount(); ++t)
    {
      const hair::StrandTile& tile = groom.tile(t);
      for (std::size_t s = 0; s < tile.strandCount(); ++s)
      {
        const glm::vec3 root = tile.nodes[s * nodes];
        if (glm::length(root - at) < radius)
        {
          sum += glm::dot(tile.nodes[s * nodes + nodes - 1] - root, normal);
          ++n;
        }
      }
    }
    *count = n;
    return n > 0 ? sum / n : 0.0;
  }

  void smoothDragEvensOutTheComb()
  {
    // Two comb strokes the opposite way along the chin's upper and lower edge leave directions
    // that differ across it; a smooth drag through the middle brings them together.
    open(kBeard);
    ModelView* view = window_->view();
    const glm::vec3 centre = view->pickAt(view->widgetPositionOf({ -7.0f, 6.6f, 0.0f }))->position;
    useBrush(hair::BrushKind::Comb, 0.6f, 1.0f);
    std::vector<glm::vec3> upper = chinPath(12);
    std::vector<glm::vec3> lower = chinPath(12);
    for (glm::vec3& p : upper)
    {
      p.y += 0.5f;
    }
    for (glm::vec3& p : lower)
    {
      p.y -= 0.5f;
    }
    std::reverse(lower.begin(), lower.end());
    drag(upper, 15);
    drag(lower, 15);
    const double combed = combSpreadNear(centre, 1.0f);
    QVERIFY2(combed > 0.01, qPrintable(QString::number(combed)));
    const hair::Image beforeSmooth = window_->session().style().comb.image;
    const std::size_t strands = window_->session().groom().strandCount();
    useBrush(hair::BrushKind::Smooth, 1.2f, 0.8f);
    QCOMPARE(window_->toolBox()->toolName(), QString("Smooth brush (M)"));
    drag(chinPath(12), 30);
    const double smoothed = combSpreadNear(centre, 1.0f);
    QVERIFY2(smoothed < 0.5 * combed, qPrintable(QString("%1 -> %2").arg(combed).arg(smoothed)));
    QCOMPARE(window_->session().groom().strandCount(), strands); // moved, none added or removed
    QCOMPARE(window_->undoStack()->undoText(), QString("smooth stroke"));
    window_->undoStack()->undo();
    QVERIFY(window_->session().style().comb.image == beforeSmooth);
  }

  void puffDragRaisesTheBeardOffTheSkin()
  {
    open(kBeard);
    ModelView* view = window_->view();
    const std::optional<SurfaceHit> hit =
      view->pickAt(view->widgetPositionOf({ -7.0f, 6.6f, 0.0f }));
    QVERIFY(hit);
    // The beard is combed down along the chin first, as a groomer would have it.
    useBrush(hair::BrushKind::Comb, 1.2f, 1.0f);
    std::vector<glm::vec3> down;
    for (int i = 0; i < 12; ++i)
    {
      down.emplace_back(-7.0f, 8.0f - 0.25f * static_cast<float>(i), 0.0f);
    }
    drag(down, 15);
    drag(down, 15);
    int n = 0;
    const double flat =
      meanTipHeight(window_->session().groom(), hit->position, hit->normal, 0.6f, &n);
    QVERIFY(n > 20);
    useBrush(hair::BrushKind::Puff, 1.2f, 1.0f);
    drag(chinPath(12), 30);
    int m = 0;
    const double puffed =
      meanTipHeight(window_->session().groom(), hit->position, hit->normal, 0.6f, &m);
    QCOMPARE(m, n);
    QVERIFY2(puffed > flat + 0.1, qPrintable(QString("%1 -> %2").arg(flat).arg(puffed)));
    QCOMPARE(window_->undoStack()->undoText(), QString("puff stroke"));
    window_->undoStack()->undo();
    QCOMPARE(meanTipHeight(window_->session().groom(), hit->position, hit->normal, 0.6f, &m), flat);
  }

  void cutDragShortensOnlyUnderTheBrush()
  {
    open(kBeard);
    const float radius = 0.8f;
    useBrush(hair::BrushKind::Cut, radius, 1.0f);
    hair::BrushSettings s = window_->toolBox()->settings();
    s.cutLength = 0.1f;
    window_->toolBox()->setSettings(s);
    QCOMPARE(window_->toolBox()->toolName(), QString("Cut brush (X)"));
    const auto lengths = [this](const std::vector<glm::vec3>& path, float from, float to)
    {
      // The longest strand and the total length of the strands rooted [from, to) from the path.
      const hair::Groom& groom = window_->session().groom();
      const int nodes = groom.nodesPerStrand();
      float longest = 0.0f;
      double total = 0.0;
      for (std::size_t t = 0; t + 1 < groom.tileCount(); ++t)
      {
        const hair::StrandTile& tile = groom.tile(t);
        for (std::size_t i = 0; i < tile.strandCount(); ++i)
        {
          const float d = distanceToPath(tile.nodes[i * nodes], path);
          if (d >= from && d < to)
          {
            longest = std::max(longest, tile.lengths[i]);
            total += tile.lengths[i];
          }
        }
      }
      return std::pair<float, double>(longest, total);
    };
    std::vector<glm::vec3> path;
    ModelView* view = window_->view();
    for (const glm::vec3& p : chinPath(12))
    {
      path.push_back(view->pickAt(QPointF(view->widgetPositionOf(p).toPoint()))->position);
    }
    const auto under = lengths(path, 0.0f, 0.3f * radius);
    const auto away = lengths(path, radius + 0.4f, 1e30f);
    QVERIFY(under.first > 0.0f && away.first > 0.0f);
    drag(chinPath(12), 30);
    const auto cutUnder = lengths(path, 0.0f, 0.3f * radius);
    const auto cutAway = lengths(path, radius + 0.4f, 1e30f);
    const float maxLength = window_->session().style().growth.maxLength;
    const float jitter = 1.0f + window_->session().style().growth.lengthJitter;
    QVERIFY2(cutUnder.first < 0.5f * under.first,
      qPrintable(QString("%1 -> %2").arg(under.first).arg(cutUnder.first)));
    QVERIFY2(cutUnder.first <= (0.1f + 1.0f / 255.0f) * maxLength * jitter + 1e-4f,
      qPrintable(QString::number(cutUnder.first)));
    QCOMPARE(cutAway.first, away.first); // away from the brush, nothing cut
    QCOMPARE(cutAway.second, away.second);
    QCOMPARE(window_->undoStack()->undoText(), QString("cut stroke"));
  }

  /// Runs xdotool with @p arguments (real X events through the server), letting the app take
  /// them as they come; false when it fails or takes over @p timeoutMs.
  static bool xdotool(const QStringList& arguments, int timeoutMs = 30000)
  {
    QProcess tool;
    tool.setProcessChannelMode(QProcess::ForwardedChannels);
    tool.start(QStringLiteral("xdotool"), arguments);
    if (!tool.waitForStarted(5000))
    {
      qWarning("xdotool did not start");
      return false;
    }
    const bool done =
      QTest::qWaitFor([&tool] { return tool.state() == QProcess::NotRunning; }, timeoutMs);
    return done && tool.exitStatus() == QProcess::NormalExit && tool.exitCode() == 0;
  }

  void animationScrubsAndPlaysWithTheMouse()
  {
    // Issue 20: the talking head's 8 frames (the jaw opens on frames 1 to 3 and 5 to 7) loaded
    // on the beard; a person clicks the timeline's slider, then Play and Pause, then Rest Pose
    // (xdotool: real X events), and the beard follows the jaw.
    QTemporaryDir frames;
    QVERIFY(frames.isValid());
    QCOMPARE(QProcess::execute(QStringLiteral(FOLLICLE_MAKE_TALKING_HEAD),
               { QStringLiteral(FOLLICLE_MESH_DIR "/head.off"), frames.path(), "8" }),
      0);
    open(kBeard);
    const hair::Groom rest = window_->session().groom();
    const float restChin = follicle::test::lowestRoot(rest);
    QVERIFY(!window_->loadAnimation(frames.filePath("none_*.off")));
    QVERIFY2(window_->lastError().contains("none_*.off"), qPrintable(window_->lastError()));
    QVERIFY2(
      window_->loadAnimation(frames.filePath("frame_*.off")), qPrintable(window_->lastError()));
    follicle::gui::Timeline* timeline = window_->timeline();
    QVERIFY(timeline->isVisible());
    QCOMPARE(timeline->frameCount(), 8);
    QCOMPARE(window_->session().frame(), follicle::StylingSession::kRestFrame);
    QVERIFY(window_->session().groom().identical(rest));
    const auto click = [](QWidget* widget, QPoint at)
    {
      const QPoint global = widget->mapToGlobal(at);
      return xdotool(
        { "mousemove", QString::number(global.x()), QString::number(global.y()), "click", "1" });
    };

    // A click two sevenths along the slider: frame 2 (or a neighbour), the jaw open.
    QSlider* slider = timeline->slider();
    QVERIFY(click(slider, QPoint(slider->width() * 2 / 7, slider->height() / 2)));
    QVERIFY(QTest::qWaitFor([this] { return window_->session().frame() >= 0; }, 10000));
    const int scrubbed = window_->session().frame();
    QVERIFY2(scrubbed >= 1 && scrubbed <= 3, qPrintable(QString::number(scrubbed)));
    QCOMPARE(slider->value(), scrubbed);
    QVERIFY(timeline->label()->text().contains(QString("frame %1/8").arg(scrubbed + 1)));
    QVERIFY(window_->session().grower().posed());
    const float openChin = follicle::test::lowestRoot(window_->session().groom());
    QVERIFY2(openChin < restChin - 0.3f, qPrintable(QString("%1 %2").arg(openChin).arg(restChin)));
    // The surface shown is the pose: its lowest point went down with the jaw.
    const double* shownBounds = window_->view()->scene()->surfaceActor()->GetBounds();
    const hair::TriangleMesh& restMesh = window_->session().brush().mesh();
    float restLowest = 1e30f;
    for (const glm::vec3& p : restMesh.positions)
    {
      restLowest = std::min(restLowest, p.y);
    }
    QVERIFY2(shownBounds[2] < restLowest - 0.1,
      qPrintable(QString("%1 %2").arg(shownBounds[2]).arg(restLowest)));

    // Play: frames follow one another by the animation's clock; Pause stops on one.
    QPushButton* play = timeline->playButton();
    QVERIFY(click(play, play->rect().center()));
    QVERIFY(QTest::qWaitFor([play] { return play->text() == QString("Pause"); }, 5000));
    std::set<int> seen;
    QVERIFY(QTest::qWaitFor(
      [this, &seen]
      {
        seen.insert(window_->session().frame());
        return seen.size() >= 3;
      },
      30000));
    QVERIFY(click(play, play->rect().center()));
    QVERIFY(QTest::qWaitFor([play] { return play->text() == QString("Play"); }, 10000));
    QVERIFY(window_->playReport().frames >= 2);
    const int paused = window_->session().frame();
    QTest::qWait(500);
    QCOMPARE(window_->session().frame(), paused);

    // Rest Pose: the static groom, bit for bit.
    QPushButton* restButton = timeline->restButton();
    QVERIFY(click(restButton, restButton->rect().center()));
    QVERIFY(QTest::qWaitFor([this]
      { return window_->session().frame() == follicle::StylingSession::kRestFrame; },
      10000));
    QVERIFY(window_->session().groom().identical(rest));
    QCOMPARE(slider->isEnabled(), true);
  }

  void curlBrushPaintedWithTheMouseCurlsTheBeardAndUndoes()
  {
    // Issue 15: a person picks the curl brush and paints across the chin with the real mouse
    // (xdotool: X events through the server, no Qt shortcuts); the beard has no curl map, so
    // the first stroke creates one, curls the strands under it and only those, and one undo
    // takes the map away with the curls.
    open(kBeard);
    QVERIFY(!window_->session().style().curlMap.present());
    const hair::Groom original = window_->session().groom();
    auto* curlButton = window_->toolBox()->findChild<QAbstractButton*>("tool-curl");
    QVERIFY(curlButton);
    const QPoint button = curlButton->mapToGlobal(curlButton->rect().center());
    QVERIFY(xdotool(
      { "mousemove", QString::number(button.x()), QString::number(button.y()), "click", "1" }));
    QVERIFY(QTest::qWaitFor(
      [this] { return window_->session().brushSettings().kind == hair::BrushKind::Curl; }, 5000));
    QVERIFY2(window_->toolBox()->toolName() == QString("Curl brush (R)"),
      qPrintable(window_->toolBox()->toolName()));
    auto* curlBox = window_->toolBox()->findChild<QWidget*>("curl-box");
    QVERIFY(curlBox && !curlBox->isHidden());
    QVERIFY(window_->toolBox()->findChild<QWidget*>("stiffness-box")->isHidden());
    hair::BrushSettings s = window_->toolBox()->settings();
    s.radius = 0.8f;
    s.strength = 1.0f;
    s.curlRadius = 1.0f;
    s.curlFrequency = 0.8f;
    window_->toolBox()->setSettings(s);
    ModelView* view = window_->view();
    std::vector<glm::vec3> path;
    QStringList stroke;
    for (const glm::vec3& p : chinPath(12))
    {
      const QPointF at = QPointF(view->widgetPositionOf(p).toPoint());
      const std::optional<SurfaceHit> hit = view->pickAt(at);
      QVERIFY(hit);
      path.push_back(hit->position);
      const QPoint global = view->mapToGlobal(at.toPoint());
      stroke << "mousemove" << QString::number(global.x()) << QString::number(global.y());
      stroke << (path.size() == 1 ? QStringList{ "mousedown", "1" }
                                  : QStringList{ "sleep", "0.03" });
    }
    stroke << "mouseup"
           << "1";
    QVERIFY(xdotool(stroke));
    QVERIFY(QTest::qWaitFor([this] { return window_->undoStack()->count() == 1; }, 10000));
    QCOMPARE(window_->undoStack()->undoText(), QString("curl stroke"));
    QVERIFY2(window_->statusBar()->currentMessage().contains("curl map"),
      qPrintable(window_->statusBar()->currentMessage()));
    // The map is there, with curl under the stroke.
    const hair::Style& style = window_->session().style();
    QVERIFY(style.curlMap.present());
    QVERIFY(style.growth.maxCurlRadius > 0.0f && style.growth.maxCurlFrequency > 0.0f);
    const hair::Image& curl = style.curlMap.image;
    for (const glm::vec3& p : path)
    {
      const hair::BrushFootprint under =
        window_->session().brush().footprint(curl.width(), curl.height(), p, 0.05f, 0.0f);
      for (const hair::TexelWeight& tw : under.texels)
      {
        const int x = static_cast<int>(tw.texel % static_cast<std::uint32_t>(curl.width()));
        const int y = static_cast<int>(tw.texel / static_cast<std::uint32_t>(curl.width()));
        QVERIFY2(curl.at(x, y, 0) > 0.5f && curl.at(x, y, 1) > 0.4f,
          qPrintable(QString("curl %1, %2 at texel %3")
                       .arg(curl.at(x, y, 0))
                       .arg(curl.at(x, y, 1))
                       .arg(tw.texel)));
      }
    }
    // The map preview shows it.
    auto* preview = window_->toolBox()->mapPreviews()->findChild<QLabel*>("preview-curl");
    QVERIFY(preview);
    QVERIFY(QTest::qWaitFor([preview] { return !preview->isHidden(); }, 5000));
    // Strands under the stroke changed; none away from it.
    const hair::Groom& curled = window_->session().groom();
    QCOMPARE(curled.strandCount(), original.strandCount());
    const int nodes = curled.nodesPerStrand();
    int changedUnder = 0;
    int changedAway = 0;
    for (std::size_t t = 0; t + 1 < curled.tileCount(); ++t)
    {
      const hair::StrandTile& a = curled.tile(t);
      const hair::StrandTile& b = original.tile(t);
      QCOMPARE(a.strandCount(), b.strandCount());
      for (std::size_t i = 0; i < a.strandCount(); ++i)
      {
        const bool moved = !std::equal(a.nodes.begin() + static_cast<std::ptrdiff_t>(i * nodes),
          a.nodes.begin() + static_cast<std::ptrdiff_t>((i + 1) * nodes),
          b.nodes.begin() + static_cast<std::ptrdiff_t>(i * nodes));
        const float d = distanceToPath(b.nodes[i * nodes], path);
        changedUnder += moved && d < 0.5f * s.radius ? 1 : 0;
        changedAway += moved && d > s.radius + 0.5f ? 1 : 0;
      }
    }
    QVERIFY2(changedUnder > 100, qPrintable(QString::number(changedUnder)));
    QCOMPARE(changedAway, 0);
    // One undo: no curl map, the strands of before bit for bit; redo curls them again.
    const hair::Groom painted = curled;
    window_->undoStack()->undo();
    QVERIFY(!window_->session().style().curlMap.present());
    QCOMPARE(window_->session().style().growth.maxCurlRadius, 0.0f);
    QVERIFY(window_->session().groom().identical(original));
    window_->undoStack()->redo();
    QVERIFY(window_->session().groom().identical(painted));
  }

  void mapBrushesHaveTheirToolsAndShowTheirMaps()
  {
    open(kBeard);
    struct Brush
    {
      hair::BrushKind kind;
      const char* name;
      const char* box;
      const char* preview;
    };
    for (const Brush& b :
      { Brush{ hair::BrushKind::Clump, "Clump brush (K)", "clump-box", "preview-clump" },
        Brush{
          hair::BrushKind::Stiffness, "Stiffness brush (G)", "stiffness-box", "preview-stiffness" },
        Brush{
          hair::BrushKind::Thickness, "Thickness brush (T)", "thickness-box", "preview-thickness" },
        Brush{ hair::BrushKind::Ageing, "Ageing brush (A)", "ageing-box", "preview-ageing" } })
    {
      useBrush(b.kind, 0.8f, 1.0f);
      QCOMPARE(window_->toolBox()->toolName(), QString(b.name));
      QVERIFY(!window_->toolBox()->findChild<QWidget*>(b.box)->isHidden());
      QVERIFY(window_->toolBox()->findChild<QWidget*>("curl-box")->isHidden());
      auto* preview = window_->toolBox()->mapPreviews()->findChild<QLabel*>(b.preview);
      QVERIFY(preview && preview->isHidden());
      const hair::Groom before = window_->session().groom();
      drag(chinPath(8), 30);
      QVERIFY(!hair::mapImage(window_->session().style(), hair::paintedMap(b.kind)).empty());
      QVERIFY(!preview->isHidden());
      // Ageing at growth time 0 shows nothing yet.
      QVERIFY(!window_->session().groom().identical(before) || b.kind == hair::BrushKind::Ageing);
    }
    QCOMPARE(window_->undoStack()->count(), 4);
  }

  void wheelBurstDrawsFewFrames()
  {
    // Eight wheel clicks queued faster than a frame of the 107k-strand beard draws are one zoom
    // and one preview frame, then the full groom once the wheel rests: a handful of frames, not
    // eight full ones replayed one after the other.
    open(kBeard);
    ModelView* view = window_->view();
    QVERIFY(window_->session().groom().strandCount() > 100000);
    QTest::qWait(50);
    QCoreApplication::processEvents();
    vtkCamera* camera = view->renderer()->GetActiveCamera();
    const double distance = camera->GetDistance();
    const std::uint64_t frames = view->framesShown();
    const std::uint64_t previews = view->previewFramesShown();
    const QPointF at(view->width() / 2.0, view->height() / 2.0);
    for (int i = 0; i < 8; ++i)
    {
      auto* wheel = new QWheelEvent(at,
        view->mapToGlobal(at.toPoint()),
        QPoint(),
        QPoint(0, 120),
        Qt::NoButton,
        Qt::NoModifier,
        Qt::NoScrollPhase,
        false);
      QCoreApplication::postEvent(view, wheel);
    }
    // The wheel rests: the full groom again.
    QTRY_VERIFY(view->framesShown() > frames && !view->scene()->strands()->GetPreview());
    QTest::qWait(400);
    QCoreApplication::processEvents();
    const std::uint64_t drawn = view->framesShown() - frames;
    QVERIFY2(drawn >= 2 && drawn <= 3, qPrintable(QString::number(drawn)));
    QVERIFY(view->previewFramesShown() > previews); // the zoom itself drew the preview
    // All eight clicks zoomed in: the camera is nearer by the eight clicks' factor together.
    QVERIFY2(camera->GetDistance() < 0.6 * distance,
      qPrintable(QString("%1 -> %2").arg(distance).arg(camera->GetDistance())));
  }

  void brushBallFollowsTheCameraUnderTheCursor()
  {
    // Issue 13: after Home the brush ball stayed where the old view had put it. The cursor
    // rests over the view; the camera turns, then View > Reset Camera: the ball is where the
    // cursor's ray meets the surface now, and with the mirror on its image is across the face.
    open(kBeard);
    window_->toolBox()->setMirror(follicle::MirrorMode::Mapping);
    ModelView* view = window_->view();
    const QPointF at = QPointF(view->widgetPositionOf({ -7.0f, 6.6f, 1.5f }).toPoint());
    clock_ += 100;
    send(view, QEvent::MouseMove, at, Qt::NoButton, Qt::NoButton, clock_);
    const std::optional<glm::vec3> first = view->scene()->brushCentre();
    QVERIFY(first);
    QVERIFY(glm::length(*first - view->pickAt(at)->position) < 0.05f);
    const std::optional<glm::vec3> image = view->scene()->mirrorBrushCentre();
    QVERIFY(image);
    QVERIFY2(image->z < -1.0f && std::abs(image->y - first->y) < 0.3f,
      qPrintable(QString("%1 %2 %3").arg(image->x).arg(image->y).arg(image->z)));
    // Turned, the cursor moves a pixel: the ball goes to what is under it in this view.
    view->renderer()->GetActiveCamera()->Azimuth(35.0);
    view->renderer()->ResetCameraClippingRange();
    view->renderNow();
    send(view, QEvent::MouseMove, at + QPointF(1.0, 0.0), Qt::NoButton, Qt::NoButton, clock_ + 20);
    send(view, QEvent::MouseMove, at, Qt::NoButton, Qt::NoButton, clock_ + 40);
    const std::optional<glm::vec3> turned = view->scene()->brushCentre();
    QVERIFY(turned);
    QVERIFY2(glm::length(*turned - *first) > 0.5f,
      qPrintable(QString::number(glm::length(*turned - *first))));
    // Home (View > Reset Camera), the cursor still: the ball is back under it.
    QAction* home = nullptr;
    for (QAction* menu : window_->menuBar()->actions())
    {
      if (menu->menu() && !home)
      {
        home = actionNamed(menu->menu()->actions(), "Reset Camera");
      }
    }
    QVERIFY(home);
    home->trigger();
    const std::optional<glm::vec3> back = view->scene()->brushCentre();
    QVERIFY(back);
    QVERIFY2(glm::length(*back - *first) < 0.05f,
      qPrintable(QString::number(glm::length(*back - *first))));
  }
};

int main(int argc, char** argv)
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  // Qt's own file dialog, whatever platform theme is installed: the tests fill it in.
  QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
  QApplication app(argc, argv);
  QApplication::setOrganizationName("FollicleTests");
  const QStringList arguments = QApplication::arguments();
  if (arguments.size() == 3 && arguments[1] == QStringLiteral("--stroke-then-wait"))
  {
    AppTest child;
    return child.strokeThenWaitToBeKilled(arguments[2]);
  }
  AppTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_app.moc"
