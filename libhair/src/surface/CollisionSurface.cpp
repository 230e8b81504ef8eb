#include "hair/surface/CollisionSurface.h"

#include "hair/core/Error.h"
#include "hair/surface/ParametricSurface.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <functional>
#include <future>
#include <limits>

namespace hair
{
namespace
{
float boxDiagonal(const std::vector<glm::vec3>& points)
{
  glm::vec3 lo(std::numeric_limits<float>::max());
  glm::vec3 hi(std::numeric_limits<float>::lowest());
  for (const glm::vec3& p : points)
  {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return points.empty() ? 0.0f : glm::length(hi - lo);
}

/// The field, its outer band widened when the default (1.5 voxels) falls short of the offset.
DistanceField buildField(const CollisionSurfaceOptions& options,
  float diagonal,
  const std::function<DistanceField(const DistanceFieldOptions&)>& build)
{
  DistanceFieldOptions field;
  field.maxVoxels = options.maxVoxels;
  field.threads = options.threads;
  DistanceField result = build(field);
  const float offset = options.offset < 0.0f ? kDefaultCollisionOffset * diagonal : options.offset;
  if (result.bandOutside() < offset * 1.05f)
  {
    field.bandOutside = offset * 1.05f;
    result = build(field);
  }
  return result;
}
} // namespace

std::shared_ptr<const CollisionSurface> CollisionSurface::fromMesh(const TriangleMesh& mesh,
  const CollisionSurfaceOptions& options)
{
  if (mesh.faces.empty())
  {
    throw Error("surface collision: the surface has no faces");
  }
  std::shared_ptr<CollisionSurface> surface(new CollisionSurface());
  CappedMesh capped = capOpenBorders(mesh);
  surface->cappedLoops_ = capped.loops;
  surface->diagonal_ = boxDiagonal(mesh.positions);
  // The exact distance's tables are one thread's work, the field's fill is parallel: side by
  // side, the fill's threads take up what the tables leave.
  std::future<MeshSignedDistance> exact =
    std::async(options.threads == 1 ? std::launch::deferred : std::launch::async,
      [&capped] { return MeshSignedDistance(capped.mesh); });
  surface->field_ = buildField(options,
    surface->diagonal_,
    [&](const DistanceFieldOptions& o) { return DistanceField::fromClosedMesh(capped.mesh, o); });
  surface->mesh_ = exact.get();
  return surface;
}

std::shared_ptr<const CollisionSurface> CollisionSurface::fromSurface(
  const ParametricSurface& parametric,
  const CollisionSurfaceOptions& options)
{
  std::shared_ptr<CollisionSurface> surface(new CollisionSurface());
  surface->parametric_ = &parametric;
  glm::vec3 lo(0.0f);
  glm::vec3 hi(0.0f);
  parametric.bounds(lo, hi);
  surface->diagonal_ = glm::length(hi - lo);
  surface->field_ = buildField(options,
    surface->diagonal_,
    [&](const DistanceFieldOptions& o) { return DistanceField::fromSurface(parametric, o); });
  return surface;
}

SignedDistanceSample CollisionSurface::exact(const glm::vec3& p, float within) const
{
  return parametric_ ? parametric_->signedDistance(p) : mesh_.sample(p, within);
}

float CollisionSurface::defaultOffset() const
{
  return kDefaultCollisionOffset * diagonal_;
}

bool CollisionSurface::serves(float offset) const
{
  return field_.bandOutside() >= resolveOffset(offset);
}

std::size_t CollisionSurface::memoryBytes() const
{
  return sizeof(*this) + field_.memoryBytes() + mesh_.memoryBytes();
}
} // namespace hair
