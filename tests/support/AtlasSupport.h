#pragma once
/**
 * @file AtlasSupport.h
 * @brief What the atlas tests check with, written apart from the atlas code: an exact
 * triangle–texel overlap test, the charts touching each texel, and the face a root lies on.
 */
#include "hair/io/MeshIO.h"
#include "hair/surface/MeshPreparation.h"
#include "hair/surface/TriangleMesh.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace follicle::test
{
/// A mesh of libcgal-demo (FOLLICLE_MESH_DIR), prepared as the app prepares it, remeshed to
/// edge length @p remesh when positive; nothing when the file is missing.
inline std::optional<hair::TriangleMesh> loadTestMesh(const std::string& name, double remesh = 0.0)
{
  const std::filesystem::path file = std::filesystem::path(FOLLICLE_MESH_DIR) / name;
  if (!std::filesystem::exists(file))
  {
    return std::nullopt;
  }
  hair::MeshPreparationOptions options;
  options.remeshEdgeLength = remesh;
  return hair::prepareMesh(hair::readOff(file), options);
}

/// True when the closed triangle @p t meets the closed square [x, x + 1] × [y, y + 1]
/// (separating axes: the square's two, the triangle's three edge normals).
inline bool triangleTouchesTexel(const std::array<glm::dvec2, 3>& t, int x, int y)
{
  const glm::dvec2 lo(x, y);
  const glm::dvec2 hi(x + 1.0, y + 1.0);
  const glm::dvec2 tLo = glm::min(t[0], glm::min(t[1], t[2]));
  const glm::dvec2 tHi = glm::max(t[0], glm::max(t[1], t[2]));
  if (tHi.x < lo.x || tHi.y < lo.y || tLo.x > hi.x || tLo.y > hi.y)
  {
    return false;
  }
  const glm::dvec2 corners[4] = { lo, { hi.x, lo.y }, hi, { lo.x, hi.y } };
  for (int i = 0; i < 3; ++i)
  {
    const glm::dvec2 a = t[i];
    const glm::dvec2 e = t[(i + 1) % 3] - a;
    glm::dvec2 n(-e.y, e.x);
    const glm::dvec2 third = t[(i + 2) % 3] - a;
    if (glm::dot(n, third) < 0.0)
    {
      n = -n;
    }
    bool allOutside = true;
    for (const glm::dvec2& c : corners)
    {
      allOutside = allOutside && glm::dot(n, c - a) < 0.0;
    }
    if (allOutside && glm::length(n) > 0.0)
    {
      return false;
    }
  }
  return true;
}

/// Per texel of a @p resolution² grid (index y · resolution + x): the charts (from
/// @p chartOfFace) whose faces' texture triangles touch it, ascending, without repeats.
inline std::vector<std::vector<std::uint32_t>> chartsPerTexel(const hair::TriangleMesh& mesh,
  const std::vector<std::uint32_t>& chartOfFace,
  int resolution)
{
  std::vector<std::vector<std::uint32_t>> out(static_cast<std::size_t>(resolution) * resolution);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    std::array<glm::dvec2, 3> t;
    for (int c = 0; c < 3; ++c)
    {
      t[c] = glm::dvec2(mesh.uvs[mesh.faces[f][c]]) * static_cast<double>(resolution);
    }
    const glm::dvec2 lo = glm::min(t[0], glm::min(t[1], t[2]));
    const glm::dvec2 hi = glm::max(t[0], glm::max(t[1], t[2]));
    for (int y = std::max(0, static_cast<int>(std::floor(lo.y)) - 1);
         y <= std::min(resolution - 1, static_cast<int>(std::floor(hi.y)) + 1);
         ++y)
    {
      for (int x = std::max(0, static_cast<int>(std::floor(lo.x)) - 1);
           x <= std::min(resolution - 1, static_cast<int>(std::floor(hi.x)) + 1);
           ++x)
      {
        if (triangleTouchesTexel(t, x, y))
        {
          auto& list = out[static_cast<std::size_t>(y) * resolution + x];
          if (std::find(list.begin(), list.end(), chartOfFace[f]) == list.end())
          {
            list.push_back(chartOfFace[f]);
          }
        }
      }
    }
  }
  for (auto& list : out)
  {
    std::sort(list.begin(), list.end());
  }
  return out;
}

/**
 * @class RootLocator
 * @brief The face of a mesh with uvs that a root lies on, found from the root's placement texel
 * (faces whose texture triangles touch it) and its position (nearest face by distance in 3D).
 */
class RootLocator
{
public:
  RootLocator(const hair::TriangleMesh& mesh, int width, int height)
    : mesh_(mesh)
    , width_(width)
    , faces_(static_cast<std::size_t>(width) * height)
  {
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    {
      std::array<glm::dvec2, 3> t;
      for (int c = 0; c < 3; ++c)
      {
        t[c] = glm::dvec2(mesh.uvs[mesh.faces[f][c]]) * glm::dvec2(width, height);
      }
      const glm::dvec2 lo = glm::min(t[0], glm::min(t[1], t[2]));
      const glm::dvec2 hi = glm::max(t[0], glm::max(t[1], t[2]));
      for (int y = std::max(0, static_cast<int>(std::floor(lo.y)));
           y <= std::min(height - 1, static_cast<int>(std::floor(hi.y)));
           ++y)
      {
        for (int x = std::max(0, static_cast<int>(std::floor(lo.x)));
             x <= std::min(width - 1, static_cast<int>(std::floor(hi.x)));
             ++x)
        {
          if (triangleTouchesTexel(t, x, y))
          {
            faces_[static_cast<std::size_t>(y) * width + x].push_back(
              static_cast<std::uint32_t>(f));
          }
        }
      }
    }
  }

  /// The face nearest @p root among those over texel @p texel (y · width + x); -1 if none.
  std::int64_t locate(const glm::vec3& root, std::uint32_t texel) const
  {
    std::int64_t best = -1;
    double bestDistance = 1e300;
    for (const std::uint32_t f : faces_[texel])
    {
      const double d = distanceToFace(root, f);
      if (d < bestDistance)
      {
        bestDistance = d;
        best = f;
      }
    }
    return best;
  }

private:
  /// Distance from @p p to face @p f (its plane inside, its nearest corner-edge outside).
  double distanceToFace(const glm::vec3& p, std::uint32_t f) const
  {
    const glm::dvec3 a(mesh_.positions[mesh_.faces[f][0]]);
    const glm::dvec3 b(mesh_.positions[mesh_.faces[f][1]]);
    const glm::dvec3 c(mesh_.positions[mesh_.faces[f][2]]);
    const glm::dvec3 q(p);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double n2 = glm::dot(n, n);
    if (!(n2 > 0.0))
    {
      return 1e300;
    }
    const glm::dvec3 onPlane = q - glm::dot(q - a, n) / n2 * n;
    const double wa = glm::dot(glm::cross(c - b, onPlane - b), n);
    const double wb = glm::dot(glm::cross(a - c, onPlane - c), n);
    const double wc = glm::dot(glm::cross(b - a, onPlane - a), n);
    if (wa >= 0.0 && wb >= 0.0 && wc >= 0.0)
    {
      return glm::length(q - onPlane);
    }
    const auto segment = [&](const glm::dvec3& s0, const glm::dvec3& s1)
    {
      const glm::dvec3 e = s1 - s0;
      const double t = std::clamp(glm::dot(q - s0, e) / std::max(glm::dot(e, e), 1e-300), 0.0, 1.0);
      return glm::length(q - (s0 + t * e));
    };
    return std::min({ segment(a, b), segment(b, c), segment(c, a) });
  }

  const hair::TriangleMesh& mesh_;
  int width_;
  std::vector<std::vector<std::uint32_t>> faces_;
};
} // namespace follicle::test
