#pragma once
/**
 * @file Mapping.h
 * @brief Surface → texture space: cylindrical, spherical, explicit UV, parametric.
 */
#include "hair/style/Style.h"
#include "hair/surface/TriangleMesh.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace hair
{
/**
 * @class ResolvedMapping
 * @brief A mapping with its frame fixed: unit axis, unit front ⟂ axis, side = axis × front.
 */
struct ResolvedMapping
{
  MappingKind kind = MappingKind::Cylindrical;
  glm::vec3 centre{ 0.0f };
  glm::vec3 axis{ 0.0f, 1.0f, 0.0f };
  glm::vec3 front{ -1.0f, 0.0f, 0.0f };
  glm::vec3 side{ 0.0f, 0.0f, 1.0f };
  float heightMin = -1.0f;
  float heightMax = 1.0f;

  /// True when u wraps around (cylindrical, spherical): texel columns are taken modulo width.
  bool wrapsU() const { return kind == MappingKind::Cylindrical || kind == MappingKind::Spherical; }
  /// Texture coordinates of an object-space point (cylindrical and spherical only).
  glm::vec2 map(const glm::vec3& p) const;
  /// True where the u of the point is undefined (on the axis, or at a pole).
  bool isSingular(const glm::vec3& p) const;
};

/**
 * Fixes the frame of @p parameters for @p mesh (centre and height range from the mesh's extent
 * along the axis when fitToSurface). Throws hair::Error for a zero axis, an axis parallel to
 * front, or ExplicitUV on a mesh without UVs.
 */
ResolvedMapping resolveMapping(const MappingParameters& parameters, const TriangleMesh& mesh);

/// Texture coordinates of one face's corners, unwrapped so that the face is contiguous.
struct FaceTexCoords
{
  std::array<glm::vec2, 3> uv;
};

/**
 * Per-face texture coordinates under @p mapping. Output shape: #F.
 * Faces straddling the u = 0/1 seam get u values beyond 1 (u + 1 for the corners below 0.5),
 * so each face is one triangle in texture space and the texel grid wraps under it: no gap, no
 * double coverage. A corner at a singular point (pole, axis) takes the mean u of the others.
 */
std::vector<FaceTexCoords> computeFaceTexCoords(const TriangleMesh& mesh,
  const ResolvedMapping& mapping);
} // namespace hair
