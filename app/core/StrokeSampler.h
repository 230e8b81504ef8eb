#pragma once
/**
 * @file StrokeSampler.h
 * @brief Turns the mouse events of a stroke into stamps spaced evenly along its path on the
 * surface, with the path's direction and the speed measured over the path.
 *
 * Mouse events come as fast as the window system gives them: a fast stroke is a few events far
 * apart, a slow one many close together. Between two events the cursor is taken to move in a
 * straight line on screen at constant speed; that line is picked onto the surface often enough
 * (every half spacing, estimated from the distance on the surface) that the stamps follow the
 * surface, not a chord below it, and a stamp is placed every `spacing × radius` of path. So a
 * fast stroke paints a continuous band, and a slow one does not stamp more often than a fast
 * one where it passes.
 */
#include "StylingSession.h"

#include <glm/ext/vector_double3.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <deque>
#include <functional>
#include <optional>
#include <vector>

namespace follicle
{
/// How a stroke is sampled.
struct StrokeSpacing
{
  float spacing = 0.25f;       ///< a stamp every this fraction of the brush radius along the path
  double speedWindow = 0.06;   ///< seconds of path the speed is measured over
  double minimumTime = 0.004;  ///< shorter spans count as this long (no infinite speeds)
  int maxPicksPerEvent = 1024; ///< at most this many picks between two events
};

/**
 * @class StrokeSampler
 * @brief Spaced stamps from a stroke's events. Picking is given as a function (display pixels,
 * origin bottom left, to a surface hit), so the sampler runs without a window in tests.
 */
class StrokeSampler
{
public:
  using Pick = std::function<std::optional<SurfaceHit>(double x, double y)>;

  explicit StrokeSampler(Pick pick, StrokeSpacing spacing = {});

  /**
   * Starts a stroke at display (@p x, @p y) at @p seconds, for a brush of @p radius (object
   * units). With @p needsDirection (the comb) the first stamp waits until the path has a
   * direction; otherwise it comes at once.
   */
  std::vector<StrokeStamp> begin(double x,
    double y,
    double seconds,
    float radius,
    bool needsDirection);
  /// The cursor moved to (@p x, @p y) at @p seconds: the stamps of the path since the last event.
  std::vector<StrokeStamp> moveTo(double x, double y, double seconds);
  /// Ends the stroke: a first stamp still waiting for a direction comes now (without one).
  std::vector<StrokeStamp> end();

  bool active() const { return active_; }
  /// Object-space length of the path on the surface so far.
  double pathLength() const { return length_; }
  /// The distance between stamps, object units.
  float stampDistance() const { return distance_; }
  /// Picks made since begin() (what the spacing costs).
  std::size_t picks() const { return picks_; }

private:
  /// A picked point of the path: where, when, and the path length up to it.
  struct PathPoint
  {
    SurfaceHit hit;
    double seconds = 0.0;
    double length = 0.0;
  };
  /// A pick along the path and when the cursor passed it.
  struct Sample
  {
    std::optional<SurfaceHit> hit;
    double seconds = 0.0;
  };
  /// Picks between two display points (x, y, seconds) until the picks are close enough on the
  /// surface; appends them (not the first) to samples_.
  void refine(const glm::dvec3& from,
    const std::optional<SurfaceHit>& fromHit,
    const glm::dvec3& to,
    const std::optional<SurfaceHit>& toHit,
    int depth);
  /// Adds samples_ to the history, then stamps along them.
  void walk(std::vector<StrokeStamp>& out);
  void visit(const std::optional<SurfaceHit>& hit, double seconds, std::vector<StrokeStamp>& out);
  void placeStamp(const SurfaceHit& hit, double seconds, std::vector<StrokeStamp>& out);
  /// Path length per second over the speed window before @p seconds.
  float speedAt(double seconds) const;

  Pick pick_;
  StrokeSpacing spacing_;
  bool active_ = false;
  bool needsDirection_ = false;
  float distance_ = 0.0f;
  double x_ = 0.0;
  double y_ = 0.0;
  double seconds_ = 0.0;
  double startSeconds_ = 0.0;
  double length_ = 0.0;
  std::size_t picks_ = 0;
  std::optional<PathPoint> last_;      ///< the last picked point; empty off the surface
  std::optional<glm::vec3> lastStamp_; ///< where the last stamp of this run went
  double sinceStamp_ = 0.0;            ///< path length since the last stamp
  std::optional<StrokeStamp> pending_; ///< a first stamp waiting for a direction
  std::deque<PathPoint> history_;      ///< recent path points, for the speed
  std::vector<Sample> samples_;        ///< the picks of the event being stamped
};
} // namespace follicle
