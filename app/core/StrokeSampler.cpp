#include "StrokeSampler.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace follicle
{
namespace
{
/// Refinement stops after this many halvings of one event's span (2^16 sub-spans).
constexpr int kMaxDepth = 16;

SurfaceHit between(const SurfaceHit& a, const SurfaceHit& b, float t)
{
  SurfaceHit hit;
  hit.position = a.position + t * (b.position - a.position);
  const glm::vec3 n = a.normal + t * (b.normal - a.normal);
  const float length = glm::length(n);
  hit.normal = length > 1e-12f ? n / length : b.normal;
  hit.face = t < 0.5f ? a.face : b.face;
  return hit;
}
} // namespace

StrokeSampler::StrokeSampler(Pick pick, StrokeSpacing spacing)
  : pick_(std::move(pick))
  , spacing_(spacing)
{
}

std::vector<StrokeStamp> StrokeSampler::begin(double x,
  double y,
  double seconds,
  float radius,
  bool needsDirection)
{
  active_ = true;
  needsDirection_ = needsDirection;
  distance_ = std::max(1e-6f, std::max(spacing_.spacing, 1e-3f) * radius);
  x_ = x;
  y_ = y;
  seconds_ = seconds;
  startSeconds_ = seconds;
  length_ = 0.0;
  picks_ = 0;
  last_.reset();
  lastStamp_.reset();
  sinceStamp_ = 0.0;
  pending_.reset();
  history_.clear();
  std::vector<StrokeStamp> out;
  ++picks_;
  samples_.clear();
  samples_.push_back({ pick_(x, y), seconds });
  walk(out);
  return out;
}

std::vector<StrokeStamp> StrokeSampler::moveTo(double x, double y, double seconds)
{
  std::vector<StrokeStamp> out;
  if (!active_)
  {
    return out;
  }
  // Time never runs backwards within a stroke (events of one timestamp are one instant).
  seconds = std::max(seconds, seconds_);
  const glm::dvec3 from(x_, y_, seconds_);
  const glm::dvec3 to(x, y, seconds);
  ++picks_;
  const std::optional<SurfaceHit> toHit = pick_(x, y);
  const std::optional<SurfaceHit> fromHit =
    last_ ? std::optional<SurfaceHit>(last_->hit) : std::nullopt;
  samples_.clear();
  refine(from, fromHit, to, toHit, 0);
  walk(out);
  x_ = x;
  y_ = y;
  seconds_ = seconds;
  return out;
}

void StrokeSampler::refine(const glm::dvec3& from,
  const std::optional<SurfaceHit>& fromHit,
  const glm::dvec3& to,
  const std::optional<SurfaceHit>& toHit,
  int depth)
{
  const double pixels = std::hypot(to.x - from.x, to.y - from.y);
  bool split = false;
  if (depth < kMaxDepth && picks_ < static_cast<std::size_t>(spacing_.maxPicksPerEvent))
  {
    if (fromHit && toHit)
    {
      // Picks half a stamp distance apart keep the stamps on the surface, not on a chord.
      split = glm::length(toHit->position - fromHit->position) > 0.5f * distance_ && pixels > 0.25;
    }
    else if (fromHit || toHit)
    {
      split = pixels > 1.0; // find the silhouette to the pixel
    }
  }
  if (!split)
  {
    samples_.push_back({ toHit, to.z });
    return;
  }
  const glm::dvec3 middle = 0.5 * (from + to);
  ++picks_;
  const std::optional<SurfaceHit> middleHit = pick_(middle.x, middle.y);
  refine(from, fromHit, middle, middleHit, depth + 1);
  refine(middle, middleHit, to, toHit, depth + 1);
}

void StrokeSampler::walk(std::vector<StrokeStamp>& out)
{
  // The event's path goes into the history first, so that a stamp's speed is measured over the
  // path around it, the rest of this event's included.
  if (!samples_.empty())
  {
    while (history_.size() > 2 &&
      history_[1].seconds < samples_.front().seconds - 2.0 * spacing_.speedWindow)
    {
      history_.pop_front();
    }
  }
  const SurfaceHit* previous = last_ ? &last_->hit : nullptr;
  double length = length_;
  for (const Sample& sample : samples_)
  {
    if (sample.hit && previous)
    {
      length += glm::length(sample.hit->position - previous->position);
    }
    if (sample.hit)
    {
      history_.push_back(PathPoint{ *sample.hit, sample.seconds, length });
    }
    previous = sample.hit ? &*sample.hit : nullptr;
  }
  for (const Sample& sample : samples_)
  {
    visit(sample.hit, sample.seconds, out);
  }
}

void StrokeSampler::visit(const std::optional<SurfaceHit>& hit,
  double seconds,
  std::vector<StrokeStamp>& out)
{
  if (!hit)
  {
    // Off the surface: the band breaks here and starts again where the cursor comes back.
    if (pending_)
    {
      out.push_back(*pending_);
      pending_.reset();
    }
    last_.reset();
    lastStamp_.reset();
    sinceStamp_ = 0.0;
    return;
  }
  if (!last_)
  {
    last_ = PathPoint{ *hit, seconds, length_ };
    placeStamp(*hit, seconds, out);
    sinceStamp_ = 0.0;
    return;
  }
  const PathPoint from = *last_;
  const double d = glm::length(hit->position - from.hit.position);
  const PathPoint to{ *hit, seconds, length_ + d };
  double covered = 0.0;
  while (d > 0.0 && sinceStamp_ + (d - covered) >= distance_)
  {
    covered += distance_ - sinceStamp_;
    const double t = std::min(1.0, covered / d);
    placeStamp(between(from.hit, *hit, static_cast<float>(t)),
      from.seconds + t * (seconds - from.seconds),
      out);
    sinceStamp_ = 0.0;
  }
  sinceStamp_ += d - covered;
  length_ += d;
  last_ = to;
}

void StrokeSampler::placeStamp(const SurfaceHit& hit, double seconds, std::vector<StrokeStamp>& out)
{
  StrokeStamp stamp;
  stamp.hit = hit;
  stamp.seconds = seconds;
  stamp.speed = speedAt(seconds);
  if (lastStamp_)
  {
    const glm::vec3 motion = hit.position - *lastStamp_;
    const float distance = glm::length(motion);
    stamp.direction = distance > 1e-12f ? motion / distance : glm::vec3(0.0f);
  }
  if (pending_)
  {
    // The first stamp takes the direction and speed of the path leaving it.
    pending_->direction = stamp.direction;
    pending_->speed = stamp.speed;
    out.push_back(*pending_);
    pending_.reset();
  }
  else if (!lastStamp_ && needsDirection_)
  {
    pending_ = stamp;
    lastStamp_ = hit.position;
    return;
  }
  out.push_back(stamp);
  lastStamp_ = hit.position;
}

float StrokeSampler::speedAt(double seconds) const
{
  if (history_.empty())
  {
    return 0.0f;
  }
  // The path length as a function of time: linear between the picked points (the cursor moves
  // at constant speed between two events).
  const auto lengthAt = [this](double t)
  {
    if (t <= history_.front().seconds)
    {
      return history_.front().length;
    }
    for (std::size_t i = 1; i < history_.size(); ++i)
    {
      const PathPoint& a = history_[i - 1];
      const PathPoint& b = history_[i];
      if (t <= b.seconds)
      {
        const double span = b.seconds - a.seconds;
        return span > 0.0 ? a.length + (t - a.seconds) / span * (b.length - a.length) : b.length;
      }
    }
    return history_.back().length;
  };
  // Over the last speedWindow; at the start of a stroke, over its first speedWindow (or as much
  // of it as the events so far cover).
  const double window = spacing_.speedWindow;
  const double first = history_.front().seconds;
  double from = seconds - window;
  double to = seconds;
  if (from < first)
  {
    from = first;
    to = std::max(seconds, std::min(first + window, history_.back().seconds));
  }
  const double span = std::max(to - from, spacing_.minimumTime);
  return static_cast<float>(std::max(0.0, lengthAt(to) - lengthAt(from)) / span);
}

std::vector<StrokeStamp> StrokeSampler::end()
{
  std::vector<StrokeStamp> out;
  if (pending_)
  {
    out.push_back(*pending_);
    pending_.reset();
  }
  active_ = false;
  return out;
}
} // namespace follicle
