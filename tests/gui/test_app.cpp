// GUI tests of the styling app: real widgets under Xvfb, real mouse events into the model view.
#include "MainWindow.h"
#include "ModelView.h"
#include "StatisticsPanel.h"
#include "ToolBox.h"

#include "hair/growth/Groom.h"
#include "hair/io/StyleIO.h"
#include "hair/style/Style.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QLabel>
#include <QMouseEvent>
#include <QProcess>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkPropCollection.h>
#include <vtkRenderer.h>

#include <glm/geometric.hpp>

#include <cstdio>
#include <memory>
#include <vector>

using follicle::SurfaceHit;
using follicle::gui::MainWindow;
using follicle::gui::ModelView;

namespace
{
follicle::gui::OpenRequest headWith(const QString& style)
{
  follicle::gui::OpenRequest request;
  request.mesh = QStringLiteral(FOLLICLE_MESH_DIR "/head.off");
  request.style = style;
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
    view->deleteSelectedStrand();
    QCOMPARE(window_->session().style().singleStrands.size(), std::size_t(0));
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
    follicle::gui::WindowOptions options;
    options.recoveryDir = recovery_.path();
    options.askToRecover = false;
    MainWindow second(options);
    second.setQuiet(true);
    second.show();
    QVERIFY(second.offerRecovery());
    QVERIFY(second.session().style().colour.image == colour);
    QVERIFY(second.session().modified());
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

    follicle::gui::WindowOptions options;
    options.recoveryDir = crashRecovery.path();
    options.askToRecover = false;
    MainWindow recovered(options);
    recovered.setQuiet(true);
    recovered.show();
    QVERIFY(recovered.offerRecovery());
    QVERIFY(recovered.session().style().colour.image == painted);
    QVERIFY(recovered.session().modified());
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
};

int main(int argc, char** argv)
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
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
