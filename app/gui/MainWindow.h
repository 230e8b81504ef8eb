#pragma once
/**
 * @file MainWindow.h
 * @brief Follicle's main window: toolbox on the left, model view on the right, menus, undo,
 * autosave and recovery, background loading with progress.
 */
#include "ModelView.h"
#include "StylingSession.h"

#include <QMainWindow>
#include <QString>

#include <atomic>
#include <functional>
#include <memory>

class QActionGroup;
class QLabel;
class QMenu;
class QTimer;
class QUndoStack;

namespace follicle::gui
{
class StatisticsPanel;
class ToolBox;

/// Where the window starts and what it may do (from the command line).
struct WindowOptions
{
  QString recoveryDir;      ///< autosave folder; empty: the user's application data folder
  bool askToRecover = true; ///< false: recover without asking (tests), or with noRecovery skip
  bool noRecovery = false;  ///< never offer recovery (screenshots)
  int threads = 0;          ///< growth threads, 0 = all cores
};

/// What to open: a mesh file or a parametric surface name, and a style (empty: a new one).
struct OpenRequest
{
  QString mesh;
  QString surface;
  QString style;
  QString volume; ///< a scalar volume whose isosurface at `iso` is the surface
  float iso = 0.0f;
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
   * dialog that can cancel. @p done runs on the GUI thread afterwards with true on success;
   * on failure a message names the file and the problem and the current session stays.
   */
  void open(const OpenRequest& request, const std::function<void(bool)>& done = {});
  /// open(), waiting for the result (tests, --screenshot). Returns success.
  bool openAndWait(const OpenRequest& request);

  /// Offers (or, per the options, takes) the recovery file left by a crashed session.
  /// Returns true when a session was recovered.
  bool offerRecovery();
  /// Writes the recovery file now (the autosave timer does it a moment after each change).
  void autosave();
  QString recoveryStylePath() const;

  /// Saves the style to @p path (atomically). Shows a message and returns false on failure.
  bool saveStyleTo(const QString& path);
  /// Writes the strands (.vtp). Returns false on failure (with a message).
  bool exportStrands(const QString& path);
  /// The window's image, as it is on screen now (after a render).
  QImage screenshot();
  bool saveScreenshot(const QString& path);

  StylingSession& session() { return session_; }
  ModelView* view() const { return view_; }
  ToolBox* toolBox() const { return toolBox_; }
  StatisticsPanel* statisticsPanel() const { return statistics_; }
  QUndoStack* undoStack() const { return undo_; }
  /// Messages are written to stderr instead of shown in dialogs (tests, --screenshot).
  void setQuiet(bool quiet) { quiet_ = quiet; }
  /// Whether the status bar shows timings (off for screenshots that must match a baseline).
  void setShowTimings(bool show) { showTimings_ = show; }
  QString lastError() const { return lastError_; }

protected:
  void closeEvent(QCloseEvent* event) override;

private:
  void buildMenus();
  void buildStatusBar();
  void applyToolSettings();
  void onEdit(const SessionEdit& edit);
  void afterTiles(const std::vector<std::size_t>& tiles);
  void sessionLoaded();
  void updateStatus();
  void updateTitle();
  void showError(const QString& title, const QString& message);
  bool maybeSave();
  void addRecent(const QString& path);
  void rebuildRecentMenu();
  void setMapping(hair::MappingKind kind);
  void openMeshDialog();
  void openVolumeDialog();
  void openStyleDialog();
  void newStyle();
  bool save();
  bool saveAs();
  void clearRecovery();
  void showShortcuts();

  WindowOptions options_;
  StylingSession session_;
  ModelView* view_ = nullptr;
  ToolBox* toolBox_ = nullptr;
  QUndoStack* undo_ = nullptr;
  QTimer* autosaveTimer_ = nullptr;
  QTimer* previewTimer_ = nullptr;
  StatisticsPanel* statistics_ = nullptr;
  QTimer* statisticsTimer_ = nullptr;
  QLabel* strandsLabel_ = nullptr;
  QLabel* updateLabel_ = nullptr;
  QLabel* fpsLabel_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QActionGroup* mappingGroup_ = nullptr;
  QString meshPath_; ///< what the surface came from: a file, or "surface:NAME"
  std::uint64_t autosavedChange_ = 0;
  bool quiet_ = false;
  bool showTimings_ = true;
  bool busy_ = false;
  QString lastError_;
  double lastUpdateMs_ = 0.0;
};
} // namespace follicle::gui
