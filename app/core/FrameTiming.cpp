#include "FrameTiming.h"

#include <algorithm>

namespace follicle
{
void FrameTiming::input(std::uint64_t eventMs, double nowMs)
{
  const auto event = static_cast<double>(eventMs);
  const double offset = nowMs - event;
  // A clock that jumped (or an event from another source) would give an input in the future:
  // the offset is kept the smallest, so every input is at most now.
  if (!offset_ || offset < *offset_)
  {
    offset_ = offset;
  }
  const double at = std::min(nowMs, event + *offset_);
  pending_ = pending_ ? std::min(*pending_, at) : at;
}

void FrameTiming::inputNow(double nowMs)
{
  pending_ = pending_ ? std::min(*pending_, nowMs) : nowMs;
}

std::optional<double> FrameTiming::frameShown(double nowMs)
{
  ++frames_;
  shown_.push_back(nowMs);
  while (shown_.size() > 2 && shown_.front() < nowMs - 10000.0)
  {
    shown_.pop_front();
  }
  if (!pending_)
  {
    return std::nullopt;
  }
  lastLatency_ = std::max(0.0, nowMs - *pending_);
  pending_.reset();
  return lastLatency_;
}

double FrameTiming::framesPerSecond(double nowMs, double windowMs) const
{
  std::size_t count = 0;
  double first = nowMs;
  double last = 0.0;
  for (const double t : shown_)
  {
    if (t >= nowMs - windowMs && t <= nowMs)
    {
      first = std::min(first, t);
      last = std::max(last, t);
      ++count;
    }
  }
  if (count < 2 || !(last > first))
  {
    return 0.0;
  }
  return static_cast<double>(count - 1) * 1000.0 / (last - first);
}
} // namespace follicle
