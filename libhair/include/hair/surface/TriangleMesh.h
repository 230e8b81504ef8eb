#pragma once
/**
 * @file TriangleMesh.h
 * @brief A triangle mesh as libhair grows hair on it, with per-face data precomputed.
 */
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hair
{
/**
 * @class TriangleMesh
 * @brief Positions, optional per-vertex normals and UVs, triangles.
 *
 * Shapes: positions, normals (optional, empty or same size as positions), uvs (optional, empty
 * or same size as positions), faces (#F, indices into positions). Faces are wound
 * counter-clockwise seen from outside, so the geometric normal points outward.
 */
struct TriangleMesh
{
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<std::array<std::uint32_t, 3>> faces;

  bool hasNormals() const { return !normals.empty() && normals.size() == positions.size(); }
  bool hasUVs() const { return !uvs.empty() && uvs.size() == positions.size(); }
};

/// Per-face data the paper precomputes: unit normal and area (object space).
struct FaceGeometry
{
  glm::vec3 normal{ 0.0f };
  float area = 0.0f;
};

/// Computes the unit normal and area of every face. Output shape: #F.
std::vector<FaceGeometry> computeFaceGeometry(const TriangleMesh& mesh);

/// Area-weighted vertex normals from the face normals. Output shape: #V.
std::vector<glm::vec3> computeVertexNormals(const TriangleMesh& mesh);

/// Total surface area.
double surfaceArea(const TriangleMesh& mesh);

/// Checks indices and coordinates; throws hair::Error naming @p source and the first problem.
void validateMesh(const TriangleMesh& mesh, const std::string& source);
} // namespace hair
