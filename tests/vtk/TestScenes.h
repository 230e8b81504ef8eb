#pragma once
/**
 * @file TestScenes.h
 * @brief Small deterministic scenes shared by the VTK tests and the image-test program.
 */
#include "hair/growth/Groom.h"
#include "hair/surface/TriangleMesh.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <numbers>

namespace follicle::test
{
/// A UV sphere centred at the origin: normals, UVs (u around Y, v from −Y to +Y), faces wound
/// counter-clockwise seen from outside.
inline hair::TriangleMesh makeSphere(float radius, int rings, int segments)
{
  hair::TriangleMesh mesh;
  const float pi = std::numbers::pi_v<float>;
  for (int i = 0; i <= rings; ++i)
  {
    const float v = static_cast<float>(i) / static_cast<float>(rings);
    const float theta = pi * (v - 0.5f); // latitude, −π/2 at the bottom
    for (int j = 0; j <= segments; ++j)
    {
      const float u = static_cast<float>(j) / static_cast<float>(segments);
      const float phi = 2.0f * pi * u;
      const glm::vec3 n(
        std::cos(theta) * std::cos(phi), std::sin(theta), -std::cos(theta) * std::sin(phi));
      mesh.positions.push_back(radius * n);
      mesh.normals.push_back(n);
      mesh.uvs.emplace_back(u, v);
    }
  }
  const auto index = [segments](int i, int j)
  { return static_cast<std::uint32_t>(i * (segments + 1) + j); };
  for (int i = 0; i < rings; ++i)
  {
    for (int j = 0; j < segments; ++j)
    {
      // Rows go up (+Y) and columns turn counter-clockwise seen from +Y: (i,j) (i,j+1) (i+1,j+1)
      // is counter-clockwise seen from outside.
      if (i > 0)
      {
        mesh.faces.push_back({ index(i, j), index(i, j + 1), index(i + 1, j + 1) });
      }
      if (i + 1 < rings)
      {
        mesh.faces.push_back({ index(i, j), index(i + 1, j + 1), index(i + 1, j) });
      }
    }
  }
  return mesh;
}

/// Appends a straight strand of @p nodes nodes from @p root along @p direction to @p tile.
inline void addStraightStrand(hair::StrandTile& tile,
  int nodes,
  glm::vec3 root,
  glm::vec3 direction,
  float length,
  glm::vec3 colour,
  std::uint32_t texel)
{
  const glm::vec3 d = glm::normalize(direction);
  for (int j = 0; j < nodes; ++j)
  {
    tile.nodes.push_back(
      root + d * (length * static_cast<float>(j) / static_cast<float>(nodes - 1)));
  }
  tile.colours.push_back(colour);
  tile.texels.push_back(texel);
  tile.lengths.push_back(length);
}

/**
 * A sphere's groom: strands standing out of the upper part of a sphere of @p radius, curving
 * down under a fake gravity, coloured by longitude, spread over a 2 × 1 grid of tiles plus the
 * single-strand tile. Deterministic: no random numbers.
 */
inline hair::Groom makeSphereGroom(float radius, int nodes, int rings, int segments)
{
  hair::Groom groom(nodes, 2, 1, 16);
  const float pi = std::numbers::pi_v<float>;
  for (int i = 0; i < rings; ++i)
  {
    const float theta = pi * (0.05f + 0.4f * static_cast<float>(i) / static_cast<float>(rings));
    for (int j = 0; j < segments; ++j)
    {
      const float u = static_cast<float>(j) / static_cast<float>(segments);
      const float phi = 2.0f * pi * u;
      const glm::vec3 n(
        std::cos(theta) * std::cos(phi), std::sin(theta), -std::cos(theta) * std::sin(phi));
      hair::StrandTile& tile = groom.tile(u < 0.5f ? 0 : 1);
      glm::vec3 p = radius * n;
      glm::vec3 d = n;
      const float step = 0.6f * radius / static_cast<float>(nodes - 1);
      for (int k = 0; k < nodes; ++k)
      {
        tile.nodes.push_back(p);
        p += step * d;
        d = glm::normalize(d + glm::vec3(0.0f, -0.25f, 0.0f));
      }
      tile.colours.emplace_back(0.5f + 0.5f * std::cos(phi), 0.3f, 0.5f - 0.5f * std::cos(phi));
      tile.texels.push_back(static_cast<std::uint32_t>(i * segments + j));
      tile.lengths.push_back(0.6f * radius);
    }
  }
  // One hand-placed strand sticking straight out of the front (−X).
  addStraightStrand(groom.tile(groom.singleStrandTileIndex()),
    nodes,
    glm::vec3(-radius, 0.0f, 0.0f),
    glm::vec3(-1.0f, 0.0f, 0.0f),
    0.5f * radius,
    glm::vec3(1.0f, 1.0f, 0.0f),
    hair::Groom::kSingleStrandTexel);
  return groom;
}
} // namespace follicle::test
