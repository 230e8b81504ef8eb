#pragma once
/**
 * @file PolygonSoup.h
 * @brief A mesh as read from a file, before preparation: any polygons, unchecked indices.
 */
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hair
{
/**
 * @class PolygonSoup
 * @brief Shapes: positions #V; polygons, each ≥ 3 indices into positions (unchecked); uvs and
 * normals optional (empty, or #V).
 */
struct PolygonSoup
{
  std::string source; ///< file name, used in error messages
  std::vector<glm::vec3> positions;
  std::vector<glm::vec2> uvs;
  std::vector<glm::vec3> normals;
  std::vector<std::vector<std::uint32_t>> polygons;
};

struct TriangleMesh;

/// @p mesh as a soup named @p source (positions, normals, UVs, one polygon per face), so that a
/// mesh made in memory (an isosurface) goes through the same preparation as a file.
PolygonSoup toPolygonSoup(const TriangleMesh& mesh, const std::string& source);
} // namespace hair
