#pragma once
/**
 * @file Animation.h
 * @brief An animation of a session's mesh (issue 20: hair on a moving face): its frame files,
 * read once, as poses of the prepared rest mesh, for StylingSession::setFrame.
 */
#include <glm/vec3.hpp>

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace follicle
{
struct SessionSurface;

/**
 * @class Animation
 * @brief The poses of a session's prepared mesh, one per frame file, bound through the rest
 * mesh file it was opened from (FrameBinding: the same vertices by position).
 */
class Animation
{
public:
  /**
   * Reads every frame @p pattern names (a glob sorted by name, a `.pvd` collection by its
   * time steps, or a blend-shape animation `.json`: AnimationFrames) and binds it to @p surface, a
   * mesh opened from a file. Throws hair::Error for a parametric surface or an isosurface (no rest
   * file to bind to), for a pattern that names no frame, and for a frame of another topology,
   * naming its file.
   */
  static std::shared_ptr<const Animation> load(const std::string& pattern,
    const SessionSurface& surface);

  std::size_t frameCount() const { return poses_.size(); }
  /// Frame @p frame's positions, one per vertex of the prepared mesh, in its order.
  const std::vector<glm::vec3>& pose(std::size_t frame) const { return poses_.at(frame); }
  /// A frame's name: its file's, or "talk.json frame 3" for a blend-shape animation's.
  const std::string& frameName(std::size_t frame) const { return names_.at(frame); }
  /// What it was loaded from (the pattern or the collection).
  const std::string& pattern() const { return pattern_; }
  /// The rest mesh file the frames are bound to (the session surface's source).
  const std::string& restFile() const { return restFile_; }

private:
  std::string pattern_;
  std::string restFile_;
  std::vector<std::string> names_;
  std::vector<std::vector<glm::vec3>> poses_;
};
} // namespace follicle
