/**
 * @file ScalarField.cpp
 * @brief Checks and conversions of scalar fields.
 */
#include "hair/iso/ScalarField.h"

#include "hair/core/Error.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace hair
{
namespace
{
std::size_t pointCount(const std::array<int, 3>& dims, const std::string& source)
{
  for (const int n : dims)
  {
    if (n < 2)
    {
      throw Error(source + ": needs at least 2 points along each axis (a 3D field), got " +
        std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
        std::to_string(dims[2]));
    }
  }
  return static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) *
    static_cast<std::size_t>(dims[2]);
}

void checkValues(const std::vector<float>& values, const std::string& source)
{
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    if (!std::isfinite(values[i]))
    {
      throw Error(source + ": value " + std::to_string(i) + " is not finite");
    }
  }
}
} // namespace

HexMesh structuredGridToHexMesh(const std::array<int, 3>& dims,
  std::vector<glm::dvec3> points,
  std::vector<float> values)
{
  const std::size_t n = pointCount(dims, "structured grid");
  if (points.size() != n || values.size() != n)
  {
    throw Error("structured grid: " + std::to_string(points.size()) + " points and " +
      std::to_string(values.size()) + " values for " + std::to_string(n) + " grid points");
  }
  HexMesh mesh;
  mesh.nodes = std::move(points);
  mesh.values = std::move(values);
  const auto id = [&](int i, int j, int k)
  { return static_cast<std::uint32_t>(i + dims[0] * (j + dims[1] * k)); };
  mesh.elements.reserve(static_cast<std::size_t>(dims[0] - 1) * (dims[1] - 1) * (dims[2] - 1));
  for (int k = 0; k + 1 < dims[2]; ++k)
  {
    for (int j = 0; j + 1 < dims[1]; ++j)
    {
      for (int i = 0; i + 1 < dims[0]; ++i)
      {
        mesh.elements.push_back({ id(i, j, k),
          id(i + 1, j, k),
          id(i + 1, j + 1, k),
          id(i, j + 1, k),
          id(i, j, k + 1),
          id(i + 1, j, k + 1),
          id(i + 1, j + 1, k + 1),
          id(i, j + 1, k + 1) });
      }
    }
  }
  return mesh;
}

std::size_t mergeCoincidentNodes(HexMesh& mesh, double tolerance)
{
  if (mesh.nodes.empty() || !(tolerance > 0.0))
  {
    return 0;
  }
  // Hash nodes into cells of size tolerance; a node merges with an earlier one in the 27 cells
  // around it.
  const auto cellOf = [tolerance](const glm::dvec3& p)
  {
    return std::array<long long, 3>{ static_cast<long long>(std::floor(p.x / tolerance)),
      static_cast<long long>(std::floor(p.y / tolerance)),
      static_cast<long long>(std::floor(p.z / tolerance)) };
  };
  const auto key = [](long long x, long long y, long long z)
  {
    return static_cast<std::uint64_t>(x) * 73856093ull ^
      static_cast<std::uint64_t>(y) * 19349663ull ^ static_cast<std::uint64_t>(z) * 83492791ull;
  };
  std::unordered_multimap<std::uint64_t, std::uint32_t> cells;
  std::vector<std::uint32_t> target(mesh.nodes.size());
  std::vector<glm::dvec3> nodes;
  std::vector<float> values;
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i)
  {
    const glm::dvec3& p = mesh.nodes[i];
    const auto c = cellOf(p);
    std::uint32_t found = std::numeric_limits<std::uint32_t>::max();
    for (long long dz = -1; dz <= 1 && found == std::numeric_limits<std::uint32_t>::max(); ++dz)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dx = -1; dx <= 1; ++dx)
        {
          const auto range = cells.equal_range(key(c[0] + dx, c[1] + dy, c[2] + dz));
          for (auto it = range.first; it != range.second; ++it)
          {
            if (glm::distance(nodes[it->second], p) <= tolerance)
            {
              found = std::min(found, it->second);
            }
          }
        }
    if (found == std::numeric_limits<std::uint32_t>::max())
    {
      found = static_cast<std::uint32_t>(nodes.size());
      nodes.push_back(p);
      values.push_back(mesh.values[i]);
      cells.emplace(key(c[0], c[1], c[2]), found);
    }
    target[i] = found;
  }
  const std::size_t removed = mesh.nodes.size() - nodes.size();
  for (auto& element : mesh.elements)
  {
    for (std::uint32_t& v : element)
    {
      v = target[v];
    }
  }
  mesh.nodes = std::move(nodes);
  mesh.values = std::move(values);
  return removed;
}

std::pair<float, float> valueRange(const std::vector<float>& values)
{
  float lo = std::numeric_limits<float>::infinity();
  float hi = -std::numeric_limits<float>::infinity();
  for (const float v : values)
  {
    if (!std::isnan(v))
    {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  return { lo, hi };
}

void validateField(const RegularGrid& grid, const std::string& source)
{
  const std::size_t n = pointCount(grid.dims, source);
  if (grid.values.size() != n)
  {
    throw Error(source + ": " + std::to_string(grid.values.size()) + " values for " +
      std::to_string(n) + " grid points");
  }
  if (n > std::size_t{ 0x7fffffff })
  {
    throw Error(source + ": more than 2^31 grid points");
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!std::isfinite(grid.spacing[a]) || grid.spacing[a] == 0.0 || !std::isfinite(grid.origin[a]))
    {
      throw Error(source + ": spacing and origin must be finite and the spacing non-zero");
    }
  }
  checkValues(grid.values, source);
}

void validateField(const HexMesh& mesh, const std::string& source)
{
  if (mesh.values.size() != mesh.nodes.size())
  {
    throw Error(source + ": " + std::to_string(mesh.values.size()) + " values for " +
      std::to_string(mesh.nodes.size()) + " nodes");
  }
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i)
  {
    const glm::dvec3& p = mesh.nodes[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    {
      throw Error(source + ": node " + std::to_string(i) + " has a non-finite coordinate");
    }
  }
  for (std::size_t e = 0; e < mesh.elements.size(); ++e)
  {
    for (const std::uint32_t v : mesh.elements[e])
    {
      if (v >= mesh.nodes.size())
      {
        throw Error(source + ": element " + std::to_string(e) + " refers to node " +
          std::to_string(v) + " of " + std::to_string(mesh.nodes.size()));
      }
    }
  }
  checkValues(mesh.values, source);
}
} // namespace hair
