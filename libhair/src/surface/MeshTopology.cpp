/**
 * @file MeshTopology.cpp
 * @brief Edge counts, components and Euler characteristic of a triangle mesh.
 */
#include "hair/surface/MeshTopology.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace hair
{
MeshTopology computeMeshTopology(const TriangleMesh& mesh)
{
  MeshTopology topology;
  topology.faces = mesh.faces.size();
  // Each directed half edge as (min, max, direction, face), sorted so equal edges are adjacent.
  struct HalfEdge
  {
    std::uint32_t lo;
    std::uint32_t hi;
    bool forward;
    std::uint32_t face;
  };
  std::vector<HalfEdge> halves;
  halves.reserve(3 * mesh.faces.size());
  std::vector<bool> used(mesh.positions.size(), false);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    const auto& face = mesh.faces[f];
    if (face[0] == face[1] || face[1] == face[2] || face[0] == face[2])
    {
      ++topology.degenerateFaces;
    }
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = face[static_cast<std::size_t>(k)];
      const std::uint32_t b = face[static_cast<std::size_t>((k + 1) % 3)];
      halves.push_back({ std::min(a, b), std::max(a, b), a < b, static_cast<std::uint32_t>(f) });
      if (a < used.size())
      {
        used[a] = true;
      }
    }
  }
  topology.vertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), true));
  std::sort(halves.begin(),
    halves.end(),
    [](const HalfEdge& x, const HalfEdge& y) { return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi; });
  std::vector<std::uint32_t> parent(mesh.faces.size());
  std::iota(parent.begin(), parent.end(), 0u);
  const auto find = [&](std::uint32_t x)
  {
    while (parent[x] != x)
    {
      x = parent[x] = parent[parent[x]];
    }
    return x;
  };
  for (std::size_t i = 0; i < halves.size();)
  {
    std::size_t j = i + 1;
    while (j < halves.size() && halves[j].lo == halves[i].lo && halves[j].hi == halves[i].hi)
    {
      ++j;
    }
    ++topology.edges;
    const std::size_t count = j - i;
    if (count == 1)
    {
      ++topology.boundaryEdges;
    }
    else if (count == 2 && halves[i].forward == halves[i + 1].forward)
    {
      ++topology.misorientedEdges;
    }
    else if (count > 2)
    {
      ++topology.nonManifoldEdges;
    }
    for (std::size_t k = i + 1; k < j; ++k)
    {
      const std::uint32_t a = find(halves[i].face);
      const std::uint32_t b = find(halves[k].face);
      parent[std::max(a, b)] = std::min(a, b);
    }
    i = j;
  }
  for (std::uint32_t f = 0; f < parent.size(); ++f)
  {
    topology.components += find(f) == f ? 1 : 0;
  }
  topology.eulerCharacteristic = static_cast<long long>(topology.vertices) -
    static_cast<long long>(topology.edges) + static_cast<long long>(topology.faces);
  return topology;
}
} // namespace hair
