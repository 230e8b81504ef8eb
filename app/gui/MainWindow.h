#pragma once
/**
 * @file MainWindow.h
 * @brief Follicle's main window: toolbox on the left, model view on the right, menus
 * (MainWindowMenus.cpp), undo, and what it drives: loading on a worker (BackgroundLoader),
 * autosave and recovery (Autosave), recent files (RecentFiles).
 */
#include "ModelView.h"
#include "SessionLoader.h"
#include "StylingSession.h"

#include <QElapsedTimer>
#include <QMainWindow>
#include <QString>

#include <cstdint>
#include <functional>

class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressDialog;
class QTimer;
class QUndoStack;

namespace follicle::gui
{
class Autosave;
class BackgroundLoader;
class RecentFiles;
class StatisticsPanel;
class StylePanel;
class Timeline;
class ToolBox;

/// Where the window starts and what it may do (from the command line).
struct WindowOptions
{
  QString recoveryDir;      ///< autosave folder; empty: the user's application data folder
  bool askToRecover = true; ///< false: recover without asking (tests), or with noRecovery skip
  bool noRecovery = false;  ///< never offer recovery (screenshots)
  int threads = 0;          ///< growth threads, 0 = all cores
};

/**
 * @class MainWindow
 * @brief Owns the StylingSession; everything the user does goes through it.
 */
class MainWindow : public QMainWindow
{
  Q_OBJECT
public:
  explicit MainWindow(WindowOptions options, QWidget* parent = nullptr);
  ~MainWindow() override;

  /**
   * Opens a surface and a style: loading and growing run on a worker thread behind a progress
   * dialog that can cancel. @p done runs on the GUI thread afterwards with the outcome. On
   * failure the progress dialog closes first, then a message (and stderr) names the file and
   * the problem; the current session, its undo history and its files stay as they were.
   * While another load runs nothing starts and @p done gets LoadStatus::Failed.
   */
  void open(const LoadRequest& request, const std::function<void(LoadStatus)>& done = {});
  /// open(), waiting for the result (tests, --screenshot). Returns success.
  bool openAndWait(const LoadRequest& request);

  /// Offers (or, per the options, takes) the recovery file left by a crashed session.
  /// Returns true when a session was recovered.
  bool offerRecovery();
  /// Writes the recovery file now (the autosave timer does it a moment after each change).
  void autosave();
  QString recoveryStylePath() const;

  /// Saves the style to @p path (atomically). Shows a message and returns false on failure.
  bool saveStyleTo(const QString& path);
  /// Writes the strands with the writer `follicle-cli stats --export` uses, in the format of
  /// @p path's extension (.vtp with every array, .hair, .obj, .usda). Returns false on
  /// failure (with a message).
  bool exportStrands(const QString& path);
  /**
   * Loads an animation of the session's mesh (issue 20: frame files of its topology, a glob or a
   * `.pvd`; Animation::load) and shows the timeline, on the rest pose. On failure a message
   * (and stderr) names the file and why; the session keeps what it had. Returns success.
   */
  bool loadAnimation(const QString& pattern);
  /// Poses the session on @p frame (StylingSession::kRestFrame: the rest pose), regrows and
  /// draws it; timed for the status bar while playing.
  void showFrame(int frame);
  Timeline* timeline() const { return timeline_; }
  /// What playing measured (status bar and stderr): growth and drawing per frame, frames that
  /// reached the screen per second.
  struct PlayReport
  {
    int frames = 0;          ///< frames grown and drawn
    double growMs = 0.0;     ///< their growth (pose, collision, regrow), summed
    double drawMs = 0.0;     ///< their render calls, summed
    double seconds = 0.0;    ///< from play to pause
    int dropped = 0;         ///< frames skipped to keep the animation's clock
    std::uint64_t shown = 0; ///< frames that reached the screen
  };
  const PlayReport& playReport() const { return play_; }

  /// The window's image, as it is on screen now (after a render).
  QImage screenshot();
  bool saveScreenshot(const QString& path);

  StylingSession& session() { return session_; }
  ModelView* view() const { return view_; }
  ToolBox* toolBox() const { return toolBox_; }
  StatisticsPanel* statisticsPanel() const { return statistics_; }
  StylePanel* stylePanel() const { return stylePanel_; }
  QUndoStack* undoStack() const { return undo_; }
  /// Messages go only to stderr, not also to dialogs (tests, --screenshot); no questions.
  void setQuiet(bool quiet) { quiet_ = quiet; }
  /// Whether the status bar shows timings (off for screenshots that must match a baseline).
  void setShowTimings(bool show) { showTimings_ = show; }
  QString lastError() const { return lastError_; }

protected:
  void closeEvent(QCloseEvent* event) override;

private:
  // Menus and status bar (MainWindowMenus.cpp).
  void buildMenus();
  void buildFileMenu();
  void buildEditMenu();
  void buildToolsMenu();
  void buildViewMenu();
  void buildMappingMenu();
  void buildHelpMenu();
  void buildStatusBar();
  void buildTimeline();
  void loadAnimationDialog();
  /// The timeline's and the status bar's view of the session's animation.
  void showAnimation();
  void updateAnimationStatus();
  void showShortcuts();

  void applyToolSettings();
  void onEdit(const SessionEdit& edit);
  /// What an undo, a redo or a parameter edit regrew: tiles, every tile, or a new grower.
  void afterEdit(const EditResult& result);
  /// A Style-panel change: checked by the format's rules, then one undoable edit that regrows
  /// what it affects; a refused value is named in the panel and the panel shows the style again.
  void editParameters(const StyleParameters& parameters, const QString& field);
  /// The toolbox's and the Style panel's views of the style (sizes, growth time, parameters).
  void showStyle();
  void afterChange();
  void showProgress();
  void closeProgress();
  void loadFinished();
  void sessionLoaded();
  void updateStatus();
  void updateTitle();
  /// Writes "follicle: TITLE: MESSAGE" to stderr and, unless quiet, shows it in a dialog.
  void showError(const QString& title, const QString& message);
  bool maybeSave();
  void setMapping(hair::MappingKind kind);
  /// A request for the current surface (what Open Style keeps).
  LoadRequest currentSurface() const;
  /// The current style's path, for requests that keep the style (empty for a new style).
  std::string currentStylePath() const;
  void openStyleDialog();
  void openMeshDialog();
  void openVolumeDialog();
  void openParametric(const QString& name);
  void openRecent(const QString& path);
  void exportDialog();
  void screenshotDialog();
  void newStyle();
  bool save();
  bool saveAs();

  WindowOptions options_;
  StylingSession session_;
  ModelView* view_ = nullptr;
  ToolBox* toolBox_ = nullptr;
  QUndoStack* undo_ = nullptr;
  BackgroundLoader* loader_ = nullptr;
  QProgressDialog* progress_ = nullptr; ///< while a load runs
  LoadRequest loading_;                 ///< what the running load opens
  std::function<void(LoadStatus)> loadDone_;
  Autosave* autosave_ = nullptr;
  RecentFiles* recent_ = nullptr;
  QTimer* previewTimer_ = nullptr;
  StatisticsPanel* statistics_ = nullptr;
  QTimer* statisticsTimer_ = nullptr;
  StylePanel* stylePanel_ = nullptr;
  QLabel* toolLabel_ = nullptr;
  QLabel* strandsLabel_ = nullptr;
  QLabel* updateLabel_ = nullptr;
  QLabel* fpsLabel_ = nullptr;
  QLabel* animationLabel_ = nullptr; ///< growth and drawing per second while playing
  Timeline* timeline_ = nullptr;
  QDockWidget* timelineDock_ = nullptr;
  PlayReport play_;
  QElapsedTimer playClock_;
  std::uint64_t shownAtPlay_ = 0;
  QActionGroup* mappingGroup_ = nullptr;
  bool quiet_ = false;
  bool showTimings_ = true;
  QString lastError_;
  double lastUpdateMs_ = 0.0;
};
} // namespace follicle::gui
