#pragma once
/**
 * @file BlendShapes.h
 * @brief An animation made of blend shapes (issue 20): a rest mesh, target meshes of its
 * topology, and a weight per shape per frame.
 */
#include "hair/surface/PolygonSoup.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace follicle
{
/**
 * @class BlendShapeAnimation
 * @brief Frame k is the rest mesh with each vertex moved by Σₛ w(k, s) dₛ: each shape's
 * displacement, scaled by its weight in that frame. A shape is a target mesh of the rest's
 * topology (d = target − rest) or a per-vertex displacement array, 3 components, of the rest
 * mesh's .vtp (or of another .vtp with its points: "file"). Read from a JSON file (paths
 * relative to its folder; a frame's missing shapes weigh 0):
 *
 *     { "rest": "head.vtp",
 *       "shapes": { "jaw_open": "jaw_open.off", "smile": { "displacement": "smile" },
 *                   "turn": { "displacement": "turn", "file": "shapes.vtp" } },
 *       "frames": [ { "jaw_open": 0 }, { "jaw_open": 0.5, "smile": 1, "turn": 0.25 } ] }
 */
class BlendShapeAnimation
{
public:
  /// Throws hair::Error naming @p file (and the mesh or frame at fault) for a missing or
  /// mistyped field, an unknown shape, a weight that is not finite, a target whose vertices
  /// or faces are not the rest mesh's, or a displacement array that is missing, not of 3
  /// components, not finite or not one a rest vertex.
  static BlendShapeAnimation read(const std::filesystem::path& file);

  std::size_t frameCount() const { return weights_.size(); }
  /// Frame @p frame's surface: the rest's faces, the blended positions.
  hair::PolygonSoup frame(std::size_t frame) const;
  const std::filesystem::path& file() const { return file_; }
  const std::filesystem::path& restFile() const { return restFile_; }
  const std::vector<std::string>& shapeNames() const { return names_; }

private:
  std::filesystem::path file_;
  std::filesystem::path restFile_;
  hair::PolygonSoup rest_;
  std::vector<std::string> names_;
  std::vector<std::vector<glm::vec3>> displacements_; ///< per shape, per vertex
  std::vector<std::vector<float>> weights_;           ///< per frame, per shape
};
} // namespace follicle
