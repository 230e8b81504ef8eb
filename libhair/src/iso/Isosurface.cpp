/**
 * @file Isosurface.cpp
 * @brief Isosurfaces of regular grids (slab-parallel, edge caches per plane) and of trilinear
 * hexahedra (shared edges keyed by their two nodes), both through the cell topology of
 * IsosurfaceCell.
 */
#include "hair/iso/Isosurface.h"

#include "iso/IsosurfaceCell.h"
#include "iso/IsosurfaceEmit.h"

#include "hair/core/Error.h"
#include "hair/core/Parallel.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>

namespace hair
{
namespace
{
using detail::addReport;
using detail::CellLoops;
using detail::elementNormal;
using detail::emitCell;
using detail::Face;
using detail::kCorner;
using detail::kEdgeCorners;
using detail::mapPoint;
using detail::spansIso;
using detail::unitOrZero;

// ---- Regular grids -------------------------------------------------------------------------

constexpr std::uint32_t kForeign = 0x80000000u;
constexpr int kSlabLayers = 8; // fixed, so the result does not depend on the thread count

struct Slab
{
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<Face> faces;
  std::vector<std::uint32_t> bottom; ///< first plane's crossings: [2·(i + nx·j) + axis]
  IsosurfaceReport report;
};

class GridExtractor
{
public:
  GridExtractor(const RegularGrid& grid, float iso)
    : grid_(grid)
    , iso_(iso)
    , nx_(grid.dims[0])
    , ny_(grid.dims[1])
    , nz_(grid.dims[2])
    , flip_(grid.spacing.x * grid.spacing.y * grid.spacing.z < 0.0)
  {
  }

  int slabCount() const { return (nz_ - 1 + kSlabLayers - 1) / kSlabLayers; }

  void run(int s, Slab& slab) const
  {
    const int k0 = s * kSlabLayers;
    const int k1 = std::min(k0 + kSlabLayers, nz_ - 1);
    const bool last = k1 == nz_ - 1;
    const std::size_t planeSize = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
    std::vector<std::uint32_t> below(2 * planeSize);
    std::vector<std::uint32_t> above(2 * planeSize);
    std::vector<std::uint32_t> vertical(planeSize);
    plane(k0, false, below, slab);
    slab.bottom = below;
    // Capacity from the first plane's crossings (x, y and z edges per layer); only speed depends
    // on it.
    const std::size_t estimate =
      std::max<std::size_t>(1024, 3 * slab.positions.size() * static_cast<std::size_t>(k1 - k0));
    slab.positions.reserve(estimate);
    slab.normals.reserve(estimate);
    slab.faces.reserve(2 * estimate);
    for (int k = k0; k < k1; ++k)
    {
      verticalEdges(k, vertical, slab);
      plane(k + 1, k + 1 == k1 && !last, above, slab);
      layer(k, below, above, vertical, slab);
      std::swap(below, above);
    }
  }

private:
  float value(int i, int j, int k) const { return grid_.values[grid_.index(i, j, k)]; }

  /// Central-difference gradient (one-sided at the boundary), in world units.
  glm::dvec3 gradient(int i, int j, int k) const
  {
    const auto diff = [&](int axis)
    {
      int lo[3] = { i, j, k };
      int hi[3] = { i, j, k };
      lo[axis] = std::max(0, lo[axis] - 1);
      hi[axis] = std::min(grid_.dims[static_cast<std::size_t>(axis)] - 1, hi[axis] + 1);
      const double span = (hi[axis] - lo[axis]) * grid_.spacing[axis];
      return span != 0.0
        ? (static_cast<double>(value(hi[0], hi[1], hi[2])) - value(lo[0], lo[1], lo[2])) / span
        : 0.0;
    };
    return { diff(0), diff(1), diff(2) };
  }

  std::uint32_t edgeVertex(int i, int j, int k, int axis, Slab& slab) const
  {
    int o[3] = { 0, 0, 0 };
    o[axis] = 1;
    const float da = value(i, j, k) - iso_;
    const float db = value(i + o[0], j + o[1], k + o[2]) - iso_;
    const double t = static_cast<double>(da) / (static_cast<double>(da) - db);
    glm::dvec3 p = grid_.point(i, j, k);
    p[axis] += t * grid_.spacing[axis];
    const glm::dvec3 g = (1.0 - t) * gradient(i, j, k) + t * gradient(i + o[0], j + o[1], k + o[2]);
    slab.positions.emplace_back(p);
    slab.normals.push_back(-unitOrZero(g));
    return static_cast<std::uint32_t>(slab.positions.size() - 1);
  }

  void plane(int k, bool foreign, std::vector<std::uint32_t>& ids, Slab& slab) const
  {
    for (int j = 0; j < ny_; ++j)
    {
      const float* row = &grid_.values[grid_.index(0, j, k)];
      const float* next = j + 1 < ny_ ? &grid_.values[grid_.index(0, j + 1, k)] : nullptr;
      for (int i = 0; i < nx_; ++i)
      {
        const std::size_t at =
          2 * (static_cast<std::size_t>(i) + static_cast<std::size_t>(nx_) * j);
        const bool in = row[i] >= iso_;
        if (i + 1 < nx_ && in != (row[i + 1] >= iso_))
        {
          ids[at] =
            foreign ? kForeign | static_cast<std::uint32_t>(at) : edgeVertex(i, j, k, 0, slab);
        }
        if (next != nullptr && in != (next[i] >= iso_))
        {
          ids[at + 1] =
            foreign ? kForeign | static_cast<std::uint32_t>(at + 1) : edgeVertex(i, j, k, 1, slab);
        }
      }
    }
  }

  void verticalEdges(int k, std::vector<std::uint32_t>& ids, Slab& slab) const
  {
    for (int j = 0; j < ny_; ++j)
    {
      const float* row = &grid_.values[grid_.index(0, j, k)];
      const float* up = &grid_.values[grid_.index(0, j, k + 1)];
      for (int i = 0; i < nx_; ++i)
      {
        if ((row[i] >= iso_) != (up[i] >= iso_))
        {
          ids[static_cast<std::size_t>(i) + static_cast<std::size_t>(nx_) * j] =
            edgeVertex(i, j, k, 2, slab);
        }
      }
    }
  }

  void layer(int k,
    const std::vector<std::uint32_t>& below,
    const std::vector<std::uint32_t>& above,
    const std::vector<std::uint32_t>& vertical,
    Slab& slab) const
  {
    const auto nx = static_cast<std::size_t>(nx_);
    for (int j = 0; j + 1 < ny_; ++j)
    {
      const float* r00 = &grid_.values[grid_.index(0, j, k)];
      const float* r10 = &grid_.values[grid_.index(0, j + 1, k)];
      const float* r01 = &grid_.values[grid_.index(0, j, k + 1)];
      const float* r11 = &grid_.values[grid_.index(0, j + 1, k + 1)];
      for (int i = 0; i + 1 < nx_; ++i)
      {
        const float v[8] = {
          r00[i], r00[i + 1], r10[i + 1], r10[i], r01[i], r01[i + 1], r11[i + 1], r11[i]
        };
        int caseIndex = 0;
        for (int c = 0; c < 8; ++c)
        {
          caseIndex |= v[c] >= iso_ ? 1 << c : 0;
        }
        if (caseIndex == 0 || caseIndex == 255)
        {
          continue;
        }
        float d[8];
        for (int c = 0; c < 8; ++c)
        {
          d[c] = v[c] - iso_;
        }
        const std::size_t p00 = static_cast<std::size_t>(i) + nx * static_cast<std::size_t>(j);
        const std::size_t p10 = p00 + 1;
        const std::size_t p01 = p00 + nx;
        const std::size_t p11 = p01 + 1;
        const std::uint32_t ev[12] = { below[2 * p00],
          below[2 * p10 + 1],
          below[2 * p01],
          below[2 * p00 + 1],
          above[2 * p00],
          above[2 * p10 + 1],
          above[2 * p01],
          above[2 * p00 + 1],
          vertical[p00],
          vertical[p10],
          vertical[p01],
          vertical[p11] };
        const auto newVertex = [&](const glm::dvec3& p)
        {
          const glm::dvec3 world = grid_.point(i, j, k) + p * grid_.spacing;
          glm::dvec3 g(0.0);
          for (const auto& corner : kCorner)
          {
            const double w = (corner[0] != 0 ? p.x : 1.0 - p.x) *
              (corner[1] != 0 ? p.y : 1.0 - p.y) * (corner[2] != 0 ? p.z : 1.0 - p.z);
            g += w * gradient(i + corner[0], j + corner[1], k + corner[2]);
          }
          slab.positions.emplace_back(world);
          slab.normals.push_back(-unitOrZero(g));
          return static_cast<std::uint32_t>(slab.positions.size() - 1);
        };
        emitCell(d, caseIndex, ev, flip_, false, newVertex, slab.faces, slab.report);
      }
    }
  }

  const RegularGrid& grid_;
  float iso_;
  int nx_;
  int ny_;
  int nz_;
  bool flip_;
};

} // namespace

TriangleMesh extractIsosurface(const RegularGrid& grid,
  float iso,
  const IsosurfaceOptions& options,
  IsosurfaceReport* report)
{
  validateField(grid, "regular grid");
  TriangleMesh mesh;
  IsosurfaceReport total;
  if (std::isfinite(iso) && spansIso(grid.values, iso))
  {
    const GridExtractor extractor(grid, iso);
    std::vector<Slab> slabs(static_cast<std::size_t>(extractor.slabCount()));
    parallelFor(slabs.size(),
      options.threads,
      [&](std::size_t s) { extractor.run(static_cast<int>(s), slabs[s]); });
    std::vector<std::uint32_t> offset(slabs.size() + 1, 0);
    std::size_t faceCount = 0;
    for (std::size_t s = 0; s < slabs.size(); ++s)
    {
      offset[s + 1] = offset[s] + static_cast<std::uint32_t>(slabs[s].positions.size());
      faceCount += slabs[s].faces.size();
      addReport(total, slabs[s].report);
    }
    mesh.positions.resize(offset.back());
    mesh.normals.resize(offset.back());
    mesh.faces.resize(faceCount);
    std::vector<std::size_t> faceOffset(slabs.size() + 1, 0);
    for (std::size_t s = 0; s < slabs.size(); ++s)
    {
      faceOffset[s + 1] = faceOffset[s] + slabs[s].faces.size();
    }
    parallelFor(slabs.size(),
      options.threads,
      [&](std::size_t s)
      {
        const Slab& slab = slabs[s];
        std::copy(slab.positions.begin(), slab.positions.end(), mesh.positions.begin() + offset[s]);
        std::copy(slab.normals.begin(), slab.normals.end(), mesh.normals.begin() + offset[s]);
        for (std::size_t f = 0; f < slab.faces.size(); ++f)
        {
          Face face = slab.faces[f];
          for (std::uint32_t& v : face)
          {
            v = (v & kForeign) != 0 ? offset[s + 1] + slabs[s + 1].bottom[v & ~kForeign]
                                    : offset[s] + v;
          }
          mesh.faces[faceOffset[s] + f] = face;
        }
      });
  }
  if (report != nullptr)
  {
    *report = total;
  }
  return mesh;
}

TriangleMesh extractIsosurface(const HexMesh& hexes,
  float iso,
  const IsosurfaceOptions& /*options*/,
  IsosurfaceReport* report)
{
  validateField(hexes, "hexahedral mesh");
  TriangleMesh mesh;
  IsosurfaceReport total;
  if (std::isfinite(iso) && spansIso(hexes.values, iso))
  {
    std::unordered_map<std::uint64_t, std::uint32_t> shared;
    for (const auto& element : hexes.elements)
    {
      float d[8];
      int caseIndex = 0;
      for (int c = 0; c < 8; ++c)
      {
        d[c] = hexes.values[element[static_cast<std::size_t>(c)]] - iso;
        caseIndex |= d[c] >= 0.0f ? 1 << c : 0;
      }
      if (caseIndex == 0 || caseIndex == 255)
      {
        continue;
      }
      glm::dvec3 x[8];
      for (int c = 0; c < 8; ++c)
      {
        x[c] = hexes.nodes[element[static_cast<std::size_t>(c)]];
      }
      glm::dmat3 jacobian;
      mapPoint(x, glm::dvec3(0.5), &jacobian);
      const bool flip = glm::determinant(jacobian) < 0.0;
      std::uint32_t ev[12] = {};
      for (int e = 0; e < 12; ++e)
      {
        const int a = kEdgeCorners[e][0];
        const int b = kEdgeCorners[e][1];
        if ((d[a] >= 0.0f) == (d[b] >= 0.0f))
        {
          continue;
        }
        const std::uint32_t na = element[static_cast<std::size_t>(a)];
        const std::uint32_t nb = element[static_cast<std::size_t>(b)];
        const std::uint32_t lo = std::min(na, nb);
        const std::uint32_t hi = std::max(na, nb);
        const auto [it, inserted] = shared.try_emplace((static_cast<std::uint64_t>(lo) << 32) | hi,
          static_cast<std::uint32_t>(mesh.positions.size()));
        ev[e] = it->second;
        if (!inserted)
        {
          continue;
        }
        // Canonical direction (lower node first), so both elements of the edge agree bit for bit.
        const double dl = static_cast<double>(hexes.values[lo]) - iso;
        const double dh = static_cast<double>(hexes.values[hi]) - iso;
        const double t = dl / (dl - dh);
        mesh.positions.emplace_back(hexes.nodes[lo] + t * (hexes.nodes[hi] - hexes.nodes[lo]));
        const double local = na == lo ? t : 1.0 - t;
        glm::dvec3 p(kCorner[a][0], kCorner[a][1], kCorner[a][2]);
        p += local *
          glm::dvec3(kCorner[b][0] - kCorner[a][0],
            kCorner[b][1] - kCorner[a][1],
            kCorner[b][2] - kCorner[a][2]);
        mesh.normals.push_back(elementNormal(x, d, p));
      }
      const auto newVertex = [&](const glm::dvec3& p)
      {
        mesh.positions.emplace_back(mapPoint(x, p, nullptr));
        mesh.normals.push_back(elementNormal(x, d, p));
        return static_cast<std::uint32_t>(mesh.positions.size() - 1);
      };
      emitCell(d, caseIndex, ev, flip, true, newVertex, mesh.faces, total);
    }
  }
  if (report != nullptr)
  {
    *report = total;
  }
  return mesh;
}

TriangleMesh extractIsosurface(const Volume& volume,
  float iso,
  const IsosurfaceOptions& options,
  IsosurfaceReport* report)
{
  const std::vector<float>* values = volume.values();
  if (values == nullptr)
  {
    throw Error(volume.source + ": holds no scalar field");
  }
  const auto [lo, hi] = valueRange(*values);
  if (!std::isfinite(iso) || !(iso > lo && iso <= hi))
  {
    std::ostringstream message;
    message << volume.source << ": isovalue " << iso << " is outside the field's range (" << lo
            << ", " << hi << "]: the isosurface would be empty";
    throw Error(message.str());
  }
  TriangleMesh mesh = volume.grid ? extractIsosurface(*volume.grid, iso, options, report)
    : volume.hexes                ? extractIsosurface(*volume.hexes, iso, options, report)
                                  : extractIsosurface(*volume.elements, iso, options, report);
  if (mesh.faces.empty())
  {
    std::ostringstream message;
    message << volume.source << ": the isosurface at " << iso << " is empty";
    throw Error(message.str());
  }
  return mesh;
}
} // namespace hair
