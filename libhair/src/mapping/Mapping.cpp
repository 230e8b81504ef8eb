#include "hair/mapping/Mapping.h"

#include "hair/core/Error.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hair
{
namespace
{
constexpr float kSingularEpsilon = 1e-6f;
} // namespace

glm::vec2 ResolvedMapping::map(const glm::vec3& p) const
{
  const glm::vec3 r = p - centre;
  const float x = glm::dot(r, front);
  const float y = glm::dot(r, side);
  // u = 0.5 faces `front`, so a face (a beard) sits in the middle of the map, far from the seam.
  const float u = 0.5f + std::atan2(y, x) / glm::two_pi<float>();
  const float h = glm::dot(r, axis);
  if (kind == MappingKind::Spherical)
  {
    const float len = glm::length(r);
    const float latitude = len > 0.0f ? std::asin(std::clamp(h / len, -1.0f, 1.0f)) : 0.0f;
    return { u, 0.5f + latitude / glm::pi<float>() };
  }
  return { u, (h - heightMin) / (heightMax - heightMin) };
}

bool ResolvedMapping::isSingular(const glm::vec3& p) const
{
  const glm::vec3 r = p - centre;
  const float radial = std::hypot(glm::dot(r, front), glm::dot(r, side));
  const float scale =
    kind == MappingKind::Spherical ? glm::length(r) : std::abs(heightMax - heightMin);
  return radial <= kSingularEpsilon * std::max(scale, 1e-30f);
}

ResolvedMapping resolveMapping(const MappingParameters& parameters, const TriangleMesh& mesh)
{
  ResolvedMapping m;
  m.kind = parameters.kind;
  if (m.kind == MappingKind::ExplicitUV)
  {
    if (!mesh.hasUVs())
    {
      throw Error("mapping 'uv' needs a mesh with texture coordinates; this mesh has none");
    }
    return m;
  }
  if (m.kind == MappingKind::Atlas)
  {
    if (!mesh.hasUVs())
    {
      throw Error("mapping 'atlas' needs the atlas's mesh (computeAtlas), with its texture "
                  "coordinates; this mesh has none");
    }
    return m;
  }
  if (m.kind == MappingKind::Parametric)
  {
    return m; // (u, v) come from the surface itself
  }
  if (glm::length(parameters.axis) <= 0.0f)
  {
    throw Error("mapping axis must not be zero");
  }
  m.axis = glm::normalize(parameters.axis);
  glm::vec3 front = parameters.front - glm::dot(parameters.front, m.axis) * m.axis;
  if (glm::length(front) < 1e-6f)
  {
    throw Error("mapping front direction must not be parallel to its axis");
  }
  m.front = glm::normalize(front);
  m.side = glm::cross(m.axis, m.front);
  m.centre = parameters.centre;
  m.heightMin = parameters.heightMin;
  m.heightMax = parameters.heightMax;
  if (parameters.fitToSurface && !mesh.positions.empty())
  {
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(-std::numeric_limits<float>::max());
    for (const glm::vec3& p : mesh.positions)
    {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    m.centre = 0.5f * (lo + hi);
    float hMin = std::numeric_limits<float>::max();
    float hMax = -hMin;
    for (const glm::vec3& p : mesh.positions)
    {
      const float h = glm::dot(p - m.centre, m.axis);
      hMin = std::min(hMin, h);
      hMax = std::max(hMax, h);
    }
    m.heightMin = hMin;
    m.heightMax = hMax;
  }
  if (!(m.heightMax > m.heightMin))
  {
    throw Error("mapping height range is empty");
  }
  return m;
}

std::vector<FaceTexCoords> computeFaceTexCoords(const TriangleMesh& mesh,
  const ResolvedMapping& mapping)
{
  std::vector<FaceTexCoords> result(mesh.faces.size());
  if (mapping.kind == MappingKind::ExplicitUV || mapping.kind == MappingKind::Parametric ||
    mapping.kind == MappingKind::Atlas)
  {
    if (!mesh.hasUVs())
    {
      throw Error("this mapping needs per-vertex texture coordinates");
    }
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        result[f].uv[c] = mesh.uvs[mesh.faces[f][c]];
      }
    }
    return result;
  }
  std::vector<glm::vec2> vertexUV(mesh.positions.size());
  std::vector<char> singular(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
  {
    vertexUV[v] = mapping.map(mesh.positions[v]);
    singular[v] = mapping.isSingular(mesh.positions[v]) ? 1 : 0;
  }
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    FaceTexCoords& t = result[f];
    int regular = 0;
    float uMin = std::numeric_limits<float>::max();
    float uMax = -uMin;
    for (int c = 0; c < 3; ++c)
    {
      const std::uint32_t v = mesh.faces[f][c];
      t.uv[c] = vertexUV[v];
      if (!singular[v])
      {
        ++regular;
        uMin = std::min(uMin, t.uv[c].x);
        uMax = std::max(uMax, t.uv[c].x);
      }
    }
    // A face spanning more than half the circle straddles the seam: unwrap its low corners.
    const bool straddles = regular >= 2 && uMax - uMin > 0.5f;
    float uSum = 0.0f;
    for (int c = 0; c < 3; ++c)
    {
      const std::uint32_t v = mesh.faces[f][c];
      if (!singular[v])
      {
        if (straddles && t.uv[c].x < 0.5f)
        {
          t.uv[c].x += 1.0f;
        }
        uSum += t.uv[c].x;
      }
    }
    const float uMean = regular > 0 ? uSum / static_cast<float>(regular) : 0.5f;
    for (int c = 0; c < 3; ++c)
    {
      if (singular[mesh.faces[f][c]])
      {
        t.uv[c].x = uMean;
      }
    }
  }
  return result;
}
} // namespace hair
