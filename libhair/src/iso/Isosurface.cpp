/**
 * @file Isosurface.cpp
 * @brief Isosurfaces of regular grids (slab-parallel, edge caches per plane) and of trilinear
 * hexahedra (shared edges keyed by their two nodes), both through the cell topology of
 * IsosurfaceCell.
 */
#include "hair/iso/Isosurface.h"

#include "iso/IsosurfaceCell.h"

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
using detail::CellLoops;
using detail::kCorner;
using detail::kEdgeCorners;
using Face = std::array<std::uint32_t, 3>;

/// Value and parameter-space gradient of the trilinear interpolant of @p d at @p p.
float trilinear(const float d[8], const glm::dvec3& p, glm::dvec3* gradient)
{
  double value = 0.0;
  glm::dvec3 g(0.0);
  for (int c = 0; c < 8; ++c)
  {
    const double wr = kCorner[c][0] != 0 ? p.x : 1.0 - p.x;
    const double ws = kCorner[c][1] != 0 ? p.y : 1.0 - p.y;
    const double wt = kCorner[c][2] != 0 ? p.z : 1.0 - p.z;
    const double sr = kCorner[c][0] != 0 ? 1.0 : -1.0;
    const double ss = kCorner[c][1] != 0 ? 1.0 : -1.0;
    const double st = kCorner[c][2] != 0 ? 1.0 : -1.0;
    value += d[c] * wr * ws * wt;
    g += static_cast<double>(d[c]) * glm::dvec3(sr * ws * wt, wr * ss * wt, wr * ws * st);
  }
  if (gradient != nullptr)
  {
    *gradient = g;
  }
  return static_cast<float>(value);
}

/// Parameter of the crossing on cell edge e (from its first corner).
glm::dvec3 crossingParameter(const float d[8], int e)
{
  const int a = kEdgeCorners[e][0];
  const int b = kEdgeCorners[e][1];
  const double t = static_cast<double>(d[a]) / (static_cast<double>(d[a]) - d[b]);
  return glm::dvec3(kCorner[a][0], kCorner[a][1], kCorner[a][2]) +
    t *
    glm::dvec3(
      kCorner[b][0] - kCorner[a][0], kCorner[b][1] - kCorner[a][1], kCorner[b][2] - kCorner[a][2]);
}

/// A few Newton steps from @p p towards the isosurface, inside the cell.
glm::dvec3 projectToSurface(const float d[8], glm::dvec3 p)
{
  for (int iteration = 0; iteration < 4; ++iteration)
  {
    glm::dvec3 g;
    const double f = trilinear(d, p, &g);
    const double g2 = glm::dot(g, g);
    if (!(g2 > 1e-30))
    {
      break;
    }
    p = glm::clamp(p - (f / g2) * g, glm::dvec3(1e-3), glm::dvec3(1.0 - 1e-3));
  }
  return p;
}

/**
 * Triangles of one cell. edgeVertex[e] holds the vertex of every crossing edge; newVertex(p)
 * makes a vertex at parameter p (a loop centre or a tube's ring). Triangles are wound with the
 * lower values in front unless @p flip. With @p centres, every loop of more than three crossings
 * is fanned from its centre (curved elements: the centre follows the element's geometry).
 */
template<class NewVertex>
void emitCell(const float d[8],
  int caseIndex,
  const std::uint32_t edgeVertex[12],
  bool flip,
  bool centres,
  NewVertex&& newVertex,
  std::vector<Face>& faces,
  IsosurfaceReport& report)
{
  const int bits = detail::decideFaces(d, caseIndex);
  const CellLoops& loops = detail::cellLoops(caseIndex, bits);
  ++report.activeCells;
  report.ambiguousFaces +=
    static_cast<std::size_t>(std::popcount(detail::ambiguousFaces(caseIndex)));
  // Loop order winds towards the inside; emit the reverse so the front faces the lower values.
  const auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    faces.push_back(flip ? Face{ a, b, c } : Face{ c, b, a });
  };
  const auto loopVertex = [&](int l, int k)
  {
    const int n = loops.begin[l + 1] - loops.begin[l];
    return edgeVertex[loops.edges[loops.begin[l] + ((k % n) + n) % n]];
  };
  const auto loopCentre = [&](int l)
  {
    glm::dvec3 sum(0.0);
    for (int k = loops.begin[l]; k < loops.begin[l + 1]; ++k)
    {
      sum += crossingParameter(d, loops.edges[k]);
    }
    return sum / static_cast<double>(loops.begin[l + 1] - loops.begin[l]);
  };
  const auto disc = [&](int l)
  {
    const int n = loops.begin[l + 1] - loops.begin[l];
    if (loops.apex[l] >= 0 && !(centres && n > 3))
    {
      const int a = loops.apex[l];
      for (int k = 1; k + 1 < n; ++k)
      {
        emit(loopVertex(l, a), loopVertex(l, a + k), loopVertex(l, a + k + 1));
      }
      return;
    }
    const std::uint32_t centre = newVertex(projectToSurface(d, loopCentre(l)));
    for (int k = 0; k < n; ++k)
    {
      emit(loopVertex(l, k), loopVertex(l, k + 1), centre);
    }
  };
  if (loops.loopCount == 1)
  {
    disc(0);
    return;
  }
  std::array<std::uint8_t, 4> piece{};
  const int pieces = detail::groupLoops(d, caseIndex, bits, loops, piece);
  for (int p = 0; p < pieces; ++p)
  {
    int members[4];
    int count = 0;
    for (int l = 0; l < loops.loopCount; ++l)
    {
      if (piece[static_cast<std::size_t>(l)] == p)
      {
        members[count++] = l;
      }
    }
    if (count != 2)
    {
      // One loop: a disc. Three or more cannot happen for a trilinear function (a piece joins
      // at most two loops); should it, discs keep the surface closed and manifold.
      for (int k = 0; k < count; ++k)
      {
        disc(members[k]);
      }
      continue;
    }
    // A tube between loops A and B: a ring W parallel to B, half way to A's centre, a zipper
    // from A to W and a strip from W to B. Every diagonal ends on a new ring vertex, so no
    // other cell can draw the same edge.
    ++report.tunnels;
    const int la = members[0];
    const int lb = members[1];
    const int na = loops.begin[la + 1] - loops.begin[la];
    const int nb = loops.begin[lb + 1] - loops.begin[lb];
    const glm::dvec3 centreA = loopCentre(la);
    std::uint32_t ring[12];
    glm::dvec3 ringParameter[12];
    for (int k = 0; k < nb; ++k)
    {
      const glm::dvec3 pb = crossingParameter(d, loops.edges[loops.begin[lb] + k]);
      ringParameter[k] = projectToSurface(d, 0.5 * (pb + centreA));
      ring[k] = newVertex(ringParameter[k]);
    }
    for (int k = 0; k < nb; ++k)
    {
      emit(loopVertex(lb, k), loopVertex(lb, k + 1), ring[k]);
      emit(loopVertex(lb, k + 1), ring[(k + 1) % nb], ring[k]);
    }
    // Zipper: A forwards, W backwards, from the ring vertex nearest A's first crossing.
    glm::dvec3 pa[12];
    for (int k = 0; k < na; ++k)
    {
      pa[k] = crossingParameter(d, loops.edges[loops.begin[la] + k]);
    }
    int j = 0;
    for (int k = 1; k < nb; ++k)
    {
      if (glm::distance(ringParameter[k], pa[0]) < glm::distance(ringParameter[j], pa[0]))
      {
        j = k;
      }
    }
    int i = 0;
    int advancedA = 0;
    int advancedW = 0;
    while (advancedA < na || advancedW < nb)
    {
      const int jPrev = (j + nb - 1) % nb;
      // Advance in proportion (never all of one loop first: the closing diagonal would repeat).
      const bool advanceA =
        advancedW == nb || (advancedA < na && (advancedA + 1) * nb <= (advancedW + 1) * na);
      if (advanceA)
      {
        emit(loopVertex(la, i), loopVertex(la, i + 1), ring[j]);
        i = (i + 1) % na;
        ++advancedA;
      }
      else
      {
        emit(ring[jPrev], ring[j], loopVertex(la, i));
        j = jPrev;
        ++advancedW;
      }
    }
  }
}

glm::vec3 unitOrZero(const glm::dvec3& v)
{
  const double length = glm::length(v);
  return length > 0.0 ? glm::vec3(v / length) : glm::vec3(0.0f);
}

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

void addReport(IsosurfaceReport& total, const IsosurfaceReport& part)
{
  total.activeCells += part.activeCells;
  total.ambiguousFaces += part.ambiguousFaces;
  total.tunnels += part.tunnels;
}

bool spansIso(const std::vector<float>& values, float iso)
{
  bool below = false;
  bool above = false;
  for (std::size_t i = 0; i < values.size() && !(below && above); ++i)
  {
    below = below || values[i] < iso;
    above = above || values[i] >= iso;
  }
  return below && above;
}

// ---- Hexahedra -----------------------------------------------------------------------------

glm::dvec3 mapPoint(const glm::dvec3 x[8], const glm::dvec3& p, glm::dmat3* jacobian)
{
  glm::dvec3 world(0.0);
  glm::dvec3 dr(0.0);
  glm::dvec3 ds(0.0);
  glm::dvec3 dt(0.0);
  for (int c = 0; c < 8; ++c)
  {
    const double wr = kCorner[c][0] != 0 ? p.x : 1.0 - p.x;
    const double ws = kCorner[c][1] != 0 ? p.y : 1.0 - p.y;
    const double wt = kCorner[c][2] != 0 ? p.z : 1.0 - p.z;
    world += wr * ws * wt * x[c];
    dr += (kCorner[c][0] != 0 ? 1.0 : -1.0) * ws * wt * x[c];
    ds += (kCorner[c][1] != 0 ? 1.0 : -1.0) * wr * wt * x[c];
    dt += (kCorner[c][2] != 0 ? 1.0 : -1.0) * wr * ws * x[c];
  }
  if (jacobian != nullptr)
  {
    *jacobian = glm::dmat3(dr, ds, dt); // columns: d world / d parameter
  }
  return world;
}

/// World-space normal (towards lower values) at parameter p of an element.
glm::vec3 elementNormal(const glm::dvec3 x[8], const float d[8], const glm::dvec3& p)
{
  glm::dmat3 jacobian;
  mapPoint(x, p, &jacobian);
  glm::dvec3 g;
  trilinear(d, p, &g);
  const double det = glm::determinant(jacobian);
  if (!(std::abs(det) > 0.0))
  {
    return glm::vec3(0.0f);
  }
  // ∇_x f = J^{-T} ∇_p f.
  return -unitOrZero(glm::transpose(glm::inverse(jacobian)) * g);
}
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
  const std::vector<float>* values = volume.grid ? &volume.grid->values
    : volume.hexes                               ? &volume.hexes->values
                                                 : nullptr;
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
                                  : extractIsosurface(*volume.hexes, iso, options, report);
  if (mesh.faces.empty())
  {
    std::ostringstream message;
    message << volume.source << ": the isosurface at " << iso << " is empty";
    throw Error(message.str());
  }
  return mesh;
}
} // namespace hair
