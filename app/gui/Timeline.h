#pragma once
/**
 * @file Timeline.h
 * @brief An animation's timeline (issue 20): play/pause, a slider to scrub, the frame shown.
 * Playing keeps the animation's own clock: each step asks for the frame due now, so when growth
 * and drawing are slower than the frame rate, frames are dropped, never queued.
 */
#include <QElapsedTimer>
#include <QStringList>
#include <QWidget>

class QLabel;
class QPushButton;
class QSlider;
class QTimer;

namespace follicle::gui
{
class Timeline : public QWidget
{
  Q_OBJECT
public:
  /// The rate an animation plays at: frames of its files per second.
  static constexpr double kFramesPerSecond = 24.0;

  explicit Timeline(QWidget* parent = nullptr);

  /// An animation of @p names.size() frames (their files' names, for the label); none: empty.
  void setFrames(const QStringList& names);
  int frameCount() const { return static_cast<int>(names_.size()); }
  /// Shows @p frame (-1: the rest pose) as the one on screen, without asking for it.
  void showFrame(int frame);
  int frame() const { return frame_; }

  bool playing() const;
  void setPlaying(bool playing);
  /// Frames that were due while the one before was still growing or drawing, since play began.
  int droppedFrames() const { return dropped_; }

  QPushButton* playButton() const { return play_; }
  QPushButton* restButton() const { return rest_; }
  QSlider* slider() const { return slider_; }
  QLabel* label() const { return label_; }

signals:
  /// The user (the slider, the rest button) or playing asks for @p frame (-1: the rest pose).
  void frameRequested(int frame);
  void playingChanged(bool playing);

private:
  void step();

  QStringList names_;
  QPushButton* play_ = nullptr;
  QPushButton* rest_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* label_ = nullptr;
  QTimer* timer_ = nullptr;
  QElapsedTimer clock_;
  int frame_ = -1;
  int startFrame_ = 0;  ///< the frame playing started from
  qint64 lastStep_ = 0; ///< frames of the clock counted so far
  int dropped_ = 0;
};
} // namespace follicle::gui
