#include "hair/surface/SignedDistance.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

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
  // Directed edges; a border edge (a, b) has no twin (b, a). Its cap face holds (b, a).
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(mesh.faces.size() * 3);
  for (const auto& f : mesh.faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++directed[edgeKey(f[static_cast<std::size_t>(k)], f[static_cast<std::size_t>((k + 1) % 3)])];
    }
  }
  // Cap edges b -> a, as outgoing lists per vertex (several where loops touch at a vertex).
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> outgoing;
  std::vector<std::uint32_t> starts;
  for (const auto& f : mesh.faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = f[static_cast<std::size_t>(k)];
      const std::uint32_t b = f[static_cast<std::size_t>((k + 1) % 3)];
      if (directed.find(edgeKey(b, a)) == directed.end())
      {
        outgoing[b].push_back(a);
        starts.push_back(b);
      }
    }
  }
  for (const std::uint32_t start : starts)
  {
    auto it = outgoing.find(start);
    if (it == outgoing.end() || it->second.empty())
    {
      continue; // already part of a walked loop
    }
    std::vector<std::uint32_t> loop;
    std::uint32_t v = start;
    while (true)
    {
      auto next = outgoing.find(v);
      if (next == outgoing.end() || next->second.empty())
      {
        break;
      }
      loop.push_back(v);
      const std::uint32_t w = next->second.back();
      next->second.pop_back();
      v = w;
      if (v == start)
      {
        break;
      }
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
  std::unordered_map<std::uint64_t, glm::vec3> edgeSum;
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
      edgeSum[edgeKey(std::min(u, v), std::max(u, v))] += faceNormals_[f];
    }
  }
  for (std::size_t f = 0; f < nf; ++f)
  {
    const auto& t = closed.faces[f];
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t u = t[static_cast<std::size_t>(k)];
      const std::uint32_t v = t[static_cast<std::size_t>((k + 1) % 3)];
      edgeNormals_[f][static_cast<std::size_t>(k)] = edgeSum[edgeKey(std::min(u, v), std::max(u, v))];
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
    faceNormals_.capacity() * sizeof(glm::vec3) + edgeNormals_.capacity() * sizeof(edgeNormals_[0]) +
    vertexNormals_.capacity() * sizeof(glm::vec3);
}
} // namespace hair
