#pragma once
/**
 * @file Autosave.h
 * @brief Autosave and crash recovery: a moment after each change the style (with its maps) and
 * a note of its surface go to a recovery folder; a clean close removes them; the next start
 * finds what a crash left.
 */
#include <QObject>
#include <QString>

#include <cstdint>
#include <optional>

class QTimer;

namespace follicle
{
class StylingSession;
}

namespace follicle::gui
{
/// What a session that did not close cleanly left in the recovery folder.
struct RecoveryRecord
{
  QString styleFile;     ///< the autosaved style, to open
  QString surface;       ///< its surface, as LoadRequest::surfaceKey() wrote it
  QString originalStyle; ///< where the style was loaded from or saved to (may be empty)
};

/**
 * @class Autosave
 * @brief Writes @p session's style into a recovery folder after changes, never during a
 * stroke, and only when it changed since it was loaded, saved or autosaved.
 */
class Autosave : public QObject
{
  Q_OBJECT
public:
  /// @p folder: the recovery folder; empty: "recovery" in the user's application data folder.
  Autosave(const StylingSession& session, QString folder, QObject* parent = nullptr);

  QString folder() const { return folder_; }
  /// The style file autosave writes.
  QString styleFile() const { return folder_ + "/style.json"; }

  /// A change was made: save a moment after the last one (1.5 s).
  void schedule();
  /// The session as it is now needs no autosave (just loaded, or saved by the user).
  void markSaved();
  /// Writes the recovery files now if the session changed since. Failures are reported
  /// through `failed`, never thrown.
  void saveNow();
  /// Removes the files autosave writes (a clean close, or a refused recovery).
  void clear();
  /// The record a crashed session left, if any.
  std::optional<RecoveryRecord> leftBehind() const;

signals:
  void failed(const QString& message);

private:
  const StylingSession& session_;
  QString folder_;
  QTimer* timer_ = nullptr;
  std::uint64_t savedChange_ = 0;
};
} // namespace follicle::gui
