#pragma once
/**
 * @file SessionLoader.h
 * @brief Opening a surface and a style and growing them, off the caller's thread: progress
 * through a callback, cancellation between tile batches, and a result that either holds a
 * grown session to adopt or says why it does not (no Qt: the app drives it through
 * gui/BackgroundLoader, tests drive it directly).
 */
#include "StylingSession.h"

#include "hair/growth/Groom.h"
#include "hair/growth/HairGrower.h"
#include "hair/style/Style.h"

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>

namespace follicle
{
/// What to open: a scalar volume's isosurface, a mesh file or a parametric surface (the first
/// of those given), and a style (empty: a new, empty one).
struct LoadRequest
{
  std::string volume; ///< a scalar volume whose isosurface at `iso` is the surface
  float iso = 0.0f;
  std::string mesh;
  /// A parametric surface's name; its dimensions are the style's "surface" ones when that names
  /// the same kind, else the defaults.
  std::string surface;
  std::string style;
  /// The session's surface when the request names it again (a style opened on it): shared, not
  /// read, prepared and given a distance field again. Ignored when its source is not this
  /// request's surfaceKey().
  std::shared_ptr<const SessionSurface> sameSurface;

  /// The surface as one string (recovery files, reopening): the mesh path, "surface:NAME" or
  /// "volume:ISO@PATH"; what SessionSurface::source holds after a load.
  std::string surfaceKey() const;
  /// The surface part of a request from a surfaceKey() string (no style).
  static LoadRequest fromSurfaceKey(const std::string& key);
};

enum class LoadStatus
{
  Loaded,
  Failed,
  Cancelled
};

/// What a load hands back: a grown session to adopt (Loaded), or why there is none.
struct LoadOutcome
{
  LoadStatus status = LoadStatus::Failed;
  std::string error; ///< Failed: the problem, naming the file
  SessionSurface surface;
  std::unique_ptr<hair::Style> style;
  std::unique_ptr<hair::HairGrower> grower;
  hair::Groom groom;
};

/// Progress in percent, rising: 10 once the style and the surface are read, 20 once the grower
/// is built, then up to 100 as tile batches grow.
using LoadProgress = std::function<void(int percent)>;

/**
 * Loads and grows @p request on the calling thread, tile batch by tile batch (the groom is
 * bit-identical to HairGrower::grow's). Calls @p progress (if set) after each step and stops
 * with LoadStatus::Cancelled before the next batch once @p cancel is set. Never throws: a
 * failure comes back as LoadStatus::Failed with the exception's message.
 */
LoadOutcome loadSession(const LoadRequest& request,
  int threads,
  const std::atomic<bool>& cancel,
  const LoadProgress& progress = {});

/// Moves a Loaded @p outcome into @p session, with @p request's style as its path.
void adoptLoaded(StylingSession& session, LoadOutcome&& outcome, const LoadRequest& request);

/**
 * @class SessionLoader
 * @brief Runs loadSession() on a worker thread of its own, one load at a time.
 *
 * The callbacks run on the worker thread: `progress` during the load, `finished` once at its
 * end with the outcome; neither may wait for the thread that calls start() or the destructor
 * (post to it instead). The destructor cancels a running load and waits for it.
 */
class SessionLoader
{
public:
  using Finished = std::function<void(LoadOutcome)>;

  SessionLoader() = default;
  ~SessionLoader();
  SessionLoader(const SessionLoader&) = delete;
  SessionLoader& operator=(const SessionLoader&) = delete;

  /// Starts loading @p request with @p threads growth threads (0 = all cores). Returns false,
  /// starting nothing, while another load runs.
  bool start(LoadRequest request, int threads, LoadProgress progress, Finished finished);
  /// Asks a running load to stop at its next tile batch (its outcome says Cancelled).
  void cancel() { cancel_.store(true); }
  /// True from start() until the load has ended (`finished` may still be running).
  bool running() const { return running_.load(); }
  /// Waits until the worker has ended, `finished` included (returns at once when none runs).
  void wait();

private:
  std::thread worker_;
  std::atomic<bool> cancel_{ false };
  std::atomic<bool> running_{ false };
};
} // namespace follicle
