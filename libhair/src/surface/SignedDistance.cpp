#include "hair/surface/SignedDistance.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace hair
{
namespace
{
std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b)
{
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

/// Angle at corner a of triangle (a, b, c).
float cornerAngle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c)
{
  const glm::vec3 u = b - a;
  const glm::vec3 v = c - a;
  return std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
}
} // namespace

CappedMesh capOpenBorders(const TriangleMesh& mesh)
{
  CappedMesh out;
  out.mesh.positions = mesh.positions;
  out.mesh.faces = mesh.faces;
  out.ownFaces = mesh.faces.size();
  // Vertices at one position are one vertex here (a UV seam duplicates them, and is no border).
  std::vector<std::uint32_t> order(mesh.positions.size());
  for (std::uint32_t i = 0; i < order.size(); ++i)
  {
    order[i] = i;
  }
  const auto less = [&](std::uint32_t a, std::uint32_t b)
  {
    const glm::vec3& p = mesh.positions[a];
    const glm::vec3& q = mesh.positions[b];
    return p.x < q.x ||
      (p.x == q.x && (p.y < q.y || (p.y == q.y && (p.z < q.z || (p.z == q.z && a < b)))));
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<std::uint32_t> weld(mesh.positions.size());
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    const bool same = k > 0 && mesh.positions[order[k]] == mesh.positions[order[k - 1]];
    weld[order[k]] = same ? weld[order[k - 1]] : order[k];
  }
  for (auto& f : out.mesh.faces)
  {
    f = { weld[f[0]], weld[f[1]], weld[f[2]] };
  }
  // Directed edges, sorted: a border edge (a, b) has no twin (b, a). Its cap face holds (b, a).
  std::vector<std::uint64_t> directed;
  directed.reserve(mesh.faces.size() * 3);
  for (const auto& f : mesh.faces)
  {
    for (std::size_t k = 0; k < 3; ++k)
    {
      directed.push_back(edgeKey(weld[f[k]], weld[f[(k + 1) % 3]]));
    }
  }
  std::vector<std::uint64_t> sorted = directed;
  std::sort(sorted.begin(), sorted.end());
  // Cap edges b -> a as (b, a) pairs, sorted by b: the outgoing cap edges of each vertex.
  std::vector<std::uint64_t> capEdges;
  for (const std::uint64_t e : directed)
  {
    const auto a = static_cast<std::uint32_t>(e >> 32);
    const auto b = static_cast<std::uint32_t>(e & 0xffffffffu);
    if (!std::binary_search(sorted.begin(), sorted.end(), edgeKey(b, a)))
    {
      capEdges.push_back(edgeKey(b, a));
    }
  }
  if (capEdges.empty())
  {
    return out;
  }
  std::sort(capEdges.begin(), capEdges.end());
  std::vector<char> used(capEdges.size(), 0);
  const auto nextUnused = [&](std::uint32_t v) -> std::size_t
  {
    auto it = std::lower_bound(capEdges.begin(), capEdges.end(), edgeKey(v, 0));
    for (; it != capEdges.end() && static_cast<std::uint32_t>(*it >> 32) == v; ++it)
    {
      const auto i = static_cast<std::size_t>(it - capEdges.begin());
      if (!used[i])
      {
        return i;
      }
    }
    return capEdges.size();
  };
  for (std::size_t startEdge = 0; startEdge < capEdges.size(); ++startEdge)
  {
    if (used[startEdge])
    {
      continue;
    }
    const auto start = static_cast<std::uint32_t>(capEdges[startEdge] >> 32);
    std::vector<std::uint32_t> loop;
    std::uint32_t v = start;
    std::size_t edge = startEdge;
    while (edge < capEdges.size())
    {
      used[edge] = 1;
      loop.push_back(v);
      v = static_cast<std::uint32_t>(capEdges[edge] & 0xffffffffu);
      if (v == start)
      {
        break;
      }
      edge = nextUnused(v);
    }
    if (loop.size() < 3 || v != start)
    {
      continue; // not a closed loop (a non-manifold fragment): nothing sensible to cap
    }
    glm::dvec3 centre(0.0);
    for (const std::uint32_t i : loop)
    {
      centre += glm::dvec3(mesh.positions[i]);
    }
    centre /= static_cast<double>(loop.size());
    const auto c = static_cast<std::uint32_t>(out.mesh.positions.size());
    out.mesh.positions.emplace_back(centre);
    for (std::size_t k = 0; k < loop.size(); ++k)
    {
      out.mesh.faces.push_back({ c, loop[k], loop[(k + 1) % loop.size()] });
    }
    ++out.loops;
  }
  return out;
}

MeshSignedDistance::MeshSignedDistance(const TriangleMesh& closed)
  : grid_(closed)
  , faces_(closed.faces)
{
  const std::size_t nf = closed.faces.size();
  faceNormals_.assign(nf, glm::vec3(0.0f));
  edgeNormals_.assign(nf, { glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f) });
  vertexNormals_.assign(closed.positions.size(), glm::vec3(0.0f));
  // Edge pseudo-normals: the sum of the faces' normals on each (undirected) edge.
  std::vector<std::pair<std::uint64_t, glm::vec3>> edgeSum;
  edgeSum.reserve(nf * 3);
  for (std::size_t f = 0; f < nf; ++f)
  {
    const auto& t = closed.faces[f];
    const glm::vec3 a = closed.positions[t[0]];
    const glm::vec3 b = closed.positions[t[1]];
    const glm::vec3 c = closed.positions[t[2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float length = glm::length(n);
    faceNormals_[f] = length > 0.0f ? n / length : glm::vec3(0.0f);
    vertexNormals_[t[0]] += cornerAngle(a, b, c) * faceNormals_[f];
    vertexNormals_[t[1]] += cornerAngle(b, c, a) * faceNormals_[f];
    vertexNormals_[t[2]] += cornerAngle(c, a, b) * faceNormals_[f];
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t u = t[static_cast<std::size_t>(k)];
      const std::uint32_t v = t[static_cast<std::size_t>((k + 1) % 3)];
      edgeSum.emplace_back(edgeKey(std::min(u, v), std::max(u, v)), faceNormals_[f]);
    }
  }
  std::sort(
    edgeSum.begin(), edgeSum.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  // Summed in place: each run of one key adds up into its first entry.
  std::vector<std::pair<std::uint64_t, glm::vec3>> sums;
  for (const auto& entry : edgeSum)
  {
    if (sums.empty() || sums.back().first != entry.first)
    {
      sums.push_back(entry);
    }
    else
    {
      sums.back().second += entry.second;
    }
  }
  for (std::size_t f = 0; f < nf; ++f)
  {
    const auto& t = closed.faces[f];
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t u = t[static_cast<std::size_t>(k)];
      const std::uint32_t v = t[static_cast<std::size_t>((k + 1) % 3)];
      const std::uint64_t key = edgeKey(std::min(u, v), std::max(u, v));
      const auto it = std::lower_bound(sums.begin(),
        sums.end(),
        key,
        [](const auto& entry, std::uint64_t k2) { return entry.first < k2; });
      edgeNormals_[f][static_cast<std::size_t>(k)] = it->second;
    }
  }
}

SignedDistanceSample MeshSignedDistance::sample(const glm::vec3& p, float within) const
{
  SignedDistanceSample s;
  ClosestFace hit = grid_.closest(p, within);
  if (!hit.found() && std::isfinite(within))
  {
    hit = grid_.closest(p);
  }
  if (!hit.found())
  {
    s.distance = std::numeric_limits<float>::max();
    s.closest = p;
    return s;
  }
  const auto& t = faces_[hit.face];
  glm::vec3 pseudo = faceNormals_[hit.face];
  switch (hit.feature)
  {
    case TriangleFeature::Face:
      break;
    case TriangleFeature::Edge01:
      pseudo = edgeNormals_[hit.face][0];
      break;
    case TriangleFeature::Edge12:
      pseudo = edgeNormals_[hit.face][1];
      break;
    case TriangleFeature::Edge20:
      pseudo = edgeNormals_[hit.face][2];
      break;
    case TriangleFeature::Vertex0:
      pseudo = vertexNormals_[t[0]];
      break;
    case TriangleFeature::Vertex1:
      pseudo = vertexNormals_[t[1]];
      break;
    case TriangleFeature::Vertex2:
      pseudo = vertexNormals_[t[2]];
      break;
  }
  const glm::vec3 away = p - hit.point;
  const float distance = std::sqrt(hit.distanceSquared);
  const bool inside = glm::dot(away, pseudo) < 0.0f;
  s.distance = inside ? -distance : distance;
  s.closest = hit.point;
  if (distance > 1e-6f * (1.0f + glm::length(p)))
  {
    s.normal = (inside ? -away : away) / distance;
  }
  else
  {
    const float length = glm::length(pseudo);
    s.normal = length > 0.0f ? pseudo / length : faceNormals_[hit.face];
  }
  return s;
}

std::size_t MeshSignedDistance::memoryBytes() const
{
  return grid_.memoryBytes() + faces_.capacity() * sizeof(faces_[0]) +
    faceNormals_.capacity() * sizeof(glm::vec3) +
    edgeNormals_.capacity() * sizeof(edgeNormals_[0]) +
    vertexNormals_.capacity() * sizeof(glm::vec3);
}
} // namespace hair
