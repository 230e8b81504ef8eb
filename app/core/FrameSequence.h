#pragma once
/**
 * @file FrameSequence.h
 * @brief An animated surface's frames (issue 20), bound to the prepared rest mesh: what
 * `follicle-cli grow --frames` and the app's animations share.
 */
#include "hair/surface/PolygonSoup.h"
#include "hair/surface/TriangleMesh.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace follicle
{
/// The files @p pattern names, sorted by name: `*` and `?` in its last component match any run
/// of characters or one character. A ParaView collection (`.pvd`, a VTK time series) names its
/// data sets instead, in the order of their time steps (relative paths from its folder). Throws
/// hair::Error naming the pattern when none matches, or the collection and the file it names
/// that does not exist.
std::vector<std::filesystem::path> listFrames(const std::string& pattern);

class BlendShapeAnimation;

/**
 * @class AnimationFrames
 * @brief An animation's frames, whatever they come from: frame files (listFrames: a glob or a
 * `.pvd`) or a blend-shape animation (`.json`: BlendShapeAnimation). Each frame is read when
 * asked for.
 */
class AnimationFrames
{
public:
  /// Throws hair::Error as listFrames or BlendShapeAnimation::read do.
  explicit AnimationFrames(const std::string& pattern);
  ~AnimationFrames();
  std::size_t size() const;
  /// A frame's name for progress and lists: its file's name, or "talk.json frame 3".
  std::string name(std::size_t frame) const;
  /// A frame's surface (its file read, or its shapes blended).
  hair::PolygonSoup surface(std::size_t frame) const;

private:
  std::vector<std::filesystem::path> files_;
  std::unique_ptr<const BlendShapeAnimation> blend_;
};

/**
 * @class FrameBinding
 * @brief Each vertex of the prepared rest mesh as the vertex of the rest mesh file it came from
 * (by its position, bit for bit: preparation copies positions and adds none), so that a frame
 * file of the file's topology gives the pose of the prepared mesh.
 */
class FrameBinding
{
public:
  /// Throws hair::Error naming @p rest's file when a prepared vertex has no source (remeshed).
  FrameBinding(const hair::PolygonSoup& rest, const hair::TriangleMesh& prepared);
  /**
   * The pose of the prepared mesh in @p frame. Throws hair::Error naming the frame's file when
   * its vertex or face count, or its faces, are not the rest file's.
   */
  std::vector<glm::vec3> pose(const hair::PolygonSoup& frame) const;

private:
  std::size_t vertices_ = 0;
  std::vector<std::vector<std::uint32_t>> polygons_;
  std::vector<std::uint32_t> source_; ///< per prepared vertex
  std::string restName_;
};

/// A ParaView collection (.pvd) of @p files (paths relative to the .pvd's folder), one time step
/// each (0, 1, 2, …), written atomically to @p path.
void writeCollection(const std::string& path, const std::vector<std::string>& files);
} // namespace follicle
