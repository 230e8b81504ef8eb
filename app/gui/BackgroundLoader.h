#pragma once
/**
 * @file BackgroundLoader.h
 * @brief The Qt side of follicle::SessionLoader: its worker's callbacks arrive as signals on
 * the GUI thread.
 */
#include "SessionLoader.h"

#include <QObject>

namespace follicle::gui
{
/**
 * @class BackgroundLoader
 * @brief Loads and grows a session on a worker thread; `progressed` and `finished` are
 * emitted on the thread that owns this object, `finished` once per started load.
 */
class BackgroundLoader : public QObject
{
  Q_OBJECT
public:
  explicit BackgroundLoader(QObject* parent = nullptr);
  /// Cancels a running load and waits for its worker (no signal follows).
  ~BackgroundLoader() override;

  /// Starts a load; false (nothing started) while one is running.
  bool start(const LoadRequest& request, int threads);
  /// Asks the running load to stop at its next tile batch.
  void cancel() { loader_.cancel(); }
  /// From start() until `finished` has been emitted.
  bool busy() const { return busy_; }
  /// The outcome of the load that just finished (valid inside a `finished` handler).
  LoadOutcome takeOutcome() { return std::move(outcome_); }

signals:
  void progressed(int percent);
  void finished();

private:
  SessionLoader loader_;
  LoadOutcome outcome_;
  bool busy_ = false;
};
} // namespace follicle::gui
