#pragma once
/**
 * @file FrameTiming.h
 * @brief What the status bar reports: the time from an input event to the frame that shows it
 * on screen, and the frame rate the screen really gets.
 *
 * Input events carry the window system's timestamp (milliseconds on its own clock). The offset
 * between that clock and this process's is taken as the smallest ever seen (an event handled
 * the moment it was made), so an event that waited in the queue while a frame was drawn counts
 * its wait: the latency is from when the user acted, not from when the app got round to it.
 * A frame is "on screen" when the widget's window has swapped its buffers.
 */
#include <cstdint>
#include <deque>
#include <optional>

namespace follicle
{
class FrameTiming
{
public:
  /// An input event stamped @p eventMs (window-system clock) arrived at @p nowMs (steady clock).
  void input(std::uint64_t eventMs, double nowMs);
  /// An input without a timestamp of its own (a key press routed elsewhere), at @p nowMs.
  void inputNow(double nowMs);
  /// A frame reached the screen at @p nowMs. Returns the latency it ended, if an input waited.
  std::optional<double> frameShown(double nowMs);

  /// Input to screen of the last frame that followed an input (ms), if any yet.
  std::optional<double> lastLatency() const { return lastLatency_; }
  /// Frames per second over the frames of the last @p windowMs before @p nowMs (0 when fewer
  /// than two frames fell in it).
  double framesPerSecond(double nowMs, double windowMs = 1000.0) const;
  /// Frames shown since construction.
  std::uint64_t frames() const { return frames_; }

private:
  std::optional<double> offset_;  ///< steady − window-system clock, smallest seen
  std::optional<double> pending_; ///< earliest input (steady clock) no frame has shown yet
  std::optional<double> lastLatency_;
  std::deque<double> shown_; ///< recent frame times
  std::uint64_t frames_ = 0;
};
} // namespace follicle
