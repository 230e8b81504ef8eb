#pragma once
/**
 * @file CollisionSurface.h
 * @brief What strands collide with: the growth surface, closed (SignedDistance.h), as a
 * narrow-band distance field for every node and its exact signed distance for the rare node the
 * field cannot settle. Built once per prepared surface and shared by every grower on it (the app
 * keeps it while the style changes).
 */
#include "hair/surface/DistanceField.h"
#include "hair/surface/SignedDistance.h"
#include "hair/surface/TriangleMesh.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <limits>
#include <memory>

namespace hair
{
class ParametricSurface;

/// The default clearance of surface collision, as a fraction of the bounding-box diagonal.
inline constexpr float kDefaultCollisionOffset = 0.004f;

struct CollisionSurfaceOptions
{
  /// The clearance the field must serve (its outer band reaches at least this far); below 0:
  /// the default offset (kDefaultCollisionOffset of the diagonal).
  float offset = -1.0f;
  std::size_t maxVoxels = DistanceFieldOptions{}.maxVoxels;
  int threads = 0; ///< 0 = all cores
};

/**
 * @class CollisionSurface
 * @brief The closed growth surface: exact signed distance and its distance field.
 */
class CollisionSurface
{
public:
  /// Closes @p mesh's open borders with caps and builds both.
  static std::shared_ptr<const CollisionSurface> fromMesh(const TriangleMesh& mesh,
    const CollisionSurfaceOptions& options = {});
  /// A parametric surface's own exact distance; @p surface must outlive the result.
  static std::shared_ptr<const CollisionSurface> fromSurface(const ParametricSurface& surface,
    const CollisionSurfaceOptions& options = {});

  /// The exact signed distance at @p p (negative inside), its closest point and the way out;
  /// @p within: a distance the surface is known to be nearer than (a faster search).
  SignedDistanceSample exact(const glm::vec3& p,
    float within = std::numeric_limits<float>::infinity()) const;
  const DistanceField& field() const { return field_; }
  /// The diagonal of the surface's bounding box.
  float diagonal() const { return diagonal_; }
  /// kDefaultCollisionOffset × diagonal().
  float defaultOffset() const;
  /// The clearance @p offset resolves to (the default for a negative one).
  float resolveOffset(float offset) const { return offset < 0.0f ? defaultOffset() : offset; }
  /// Whether the field's band reaches far enough to serve @p offset (else build another).
  bool serves(float offset) const;
  /// Open border loops closed by caps (0 for a closed mesh or a parametric surface).
  std::size_t cappedLoops() const { return cappedLoops_; }
  std::size_t memoryBytes() const;

private:
  CollisionSurface() = default;
  DistanceField field_;
  MeshSignedDistance mesh_;
  const ParametricSurface* parametric_ = nullptr;
  float diagonal_ = 0.0f;
  std::size_t cappedLoops_ = 0;
};
} // namespace hair
