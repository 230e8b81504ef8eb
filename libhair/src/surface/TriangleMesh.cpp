/**
 * @file TriangleMesh.cpp
 * @brief Per-face geometry, vertex normals, area and validation of a TriangleMesh.
 */
#include "hair/surface/TriangleMesh.h"

#include "hair/core/Error.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <string>

namespace hair
{
namespace
{
// Twice the area vector of face f, in double: the long thin faces of scanned meshes lose most
// of their area to cancellation in float.
glm::dvec3 doubledAreaVector(const TriangleMesh& mesh, const std::array<std::uint32_t, 3>& f)
{
  const glm::dvec3 a(mesh.positions[f[0]]);
  const glm::dvec3 b(mesh.positions[f[1]]);
  const glm::dvec3 c(mesh.positions[f[2]]);
  return glm::cross(b - a, c - a);
}

bool isFinite(const glm::vec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool isFinite(const glm::vec2& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y);
}
} // namespace

std::vector<FaceGeometry> computeFaceGeometry(const TriangleMesh& mesh)
{
  std::vector<FaceGeometry> result(mesh.faces.size());
  for (std::size_t i = 0; i < mesh.faces.size(); ++i)
  {
    const glm::dvec3 n2 = doubledAreaVector(mesh, mesh.faces[i]);
    const double length = glm::length(n2);
    result[i].area = static_cast<float>(0.5 * length);
    // A degenerate face keeps a zero normal rather than NaN: callers weight by area anyway.
    if (length > 0.0)
    {
      result[i].normal = glm::vec3(n2 / length);
    }
  }
  return result;
}

std::vector<glm::vec3> computeVertexNormals(const TriangleMesh& mesh)
{
  // The unnormalised cross product is the face normal times twice its area: summing it weights
  // each face by its area.
  std::vector<glm::dvec3> sums(mesh.positions.size(), glm::dvec3(0.0));
  for (const auto& f : mesh.faces)
  {
    const glm::dvec3 n2 = doubledAreaVector(mesh, f);
    for (const std::uint32_t v : f)
    {
      sums[v] += n2;
    }
  }
  std::vector<glm::vec3> normals(mesh.positions.size(), glm::vec3(0.0f));
  for (std::size_t i = 0; i < sums.size(); ++i)
  {
    const double length = glm::length(sums[i]);
    if (length > 0.0)
    {
      normals[i] = glm::vec3(sums[i] / length);
    }
  }
  return normals;
}

double surfaceArea(const TriangleMesh& mesh)
{
  double area = 0.0;
  for (const auto& f : mesh.faces)
  {
    area += 0.5 * glm::length(doubledAreaVector(mesh, f));
  }
  return area;
}

void validateMesh(const TriangleMesh& mesh, const std::string& source)
{
  const std::size_t nv = mesh.positions.size();
  for (std::size_t i = 0; i < nv; ++i)
  {
    if (!isFinite(mesh.positions[i]))
    {
      throw Error(source + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
    }
  }
  if (!mesh.normals.empty() && mesh.normals.size() != nv)
  {
    throw Error(source + ": " + std::to_string(mesh.normals.size()) + " normals but the mesh has " +
      std::to_string(nv) + " vertices");
  }
  if (!mesh.uvs.empty() && mesh.uvs.size() != nv)
  {
    throw Error(source + ": " + std::to_string(mesh.uvs.size()) + " uvs but the mesh has " +
      std::to_string(nv) + " vertices");
  }
  for (std::size_t i = 0; i < mesh.normals.size(); ++i)
  {
    if (!isFinite(mesh.normals[i]))
    {
      throw Error(source + ": normal " + std::to_string(i) + " is not finite");
    }
  }
  for (std::size_t i = 0; i < mesh.uvs.size(); ++i)
  {
    if (!isFinite(mesh.uvs[i]))
    {
      throw Error(source + ": uv " + std::to_string(i) + " is not finite");
    }
  }
  for (std::size_t i = 0; i < mesh.faces.size(); ++i)
  {
    for (const std::uint32_t v : mesh.faces[i])
    {
      if (v >= nv)
      {
        throw Error(source + ": face " + std::to_string(i) + " refers to vertex " +
          std::to_string(v) + " but the mesh has " + std::to_string(nv) + " vertices");
      }
    }
  }
  if (mesh.faces.empty())
  {
    throw Error(source + ": no faces");
  }
}
} // namespace hair
