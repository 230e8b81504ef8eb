/**
 * @file ElementMesh.cpp
 * @brief Cell types, their node layouts (VTK's) and the checks of an element mesh.
 */
#include "hair/iso/ElementMesh.h"

#include "iso/ElementBasis.h"

#include "hair/core/Error.h"
#include "hair/core/Parallel.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace hair
{
namespace
{
/// VTK's hexahedron corners at (r, s, t).
constexpr int kCorner[8][3] = { { 0, 0, 0 },
  { 1, 0, 0 },
  { 1, 1, 0 },
  { 0, 1, 0 },
  { 0, 0, 1 },
  { 1, 0, 1 },
  { 1, 1, 1 },
  { 0, 1, 1 } };

std::vector<glm::dvec3> hexParameters(int p, bool serendipity)
{
  const int n = p + 1;
  std::vector<glm::dvec3> params(static_cast<std::size_t>(n) * n * n);
  // The inverse of VTK's PointIndexFromIJK: every lattice point (i, j, k) has one index.
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const bool ib = i == 0 || i == p;
        const bool jb = j == 0 || j == p;
        const bool kb = k == 0 || k == p;
        const int boundaries = (ib ? 1 : 0) + (jb ? 1 : 0) + (kb ? 1 : 0);
        int index = 0;
        const int e = p - 1;
        if (boundaries == 3)
        {
          index = (i != 0 ? (j != 0 ? 2 : 1) : (j != 0 ? 3 : 0)) + (k != 0 ? 4 : 0);
        }
        else if (boundaries == 2)
        {
          if (!ib)
          {
            index = 8 + (i - 1) + (j != 0 ? 2 * e : 0) + (k != 0 ? 4 * e : 0);
          }
          else if (!jb)
          {
            index = 8 + (j - 1) + (i != 0 ? e : 3 * e) + (k != 0 ? 4 * e : 0);
          }
          else
          {
            index = 8 + 8 * e + (k - 1) + e * (i != 0 ? (j != 0 ? 2 : 1) : (j != 0 ? 3 : 0));
          }
        }
        else if (boundaries == 1)
        {
          int offset = 8 + 12 * e;
          if (ib)
          {
            index = offset + (j - 1) + e * (k - 1) + (i != 0 ? e * e : 0);
          }
          else if (jb)
          {
            offset += 2 * e * e;
            index = offset + (i - 1) + e * (k - 1) + (j != 0 ? e * e : 0);
          }
          else
          {
            offset += 4 * e * e;
            index = offset + (i - 1) + e * (j - 1) + (k != 0 ? e * e : 0);
          }
        }
        else
        {
          index = 8 + 12 * e + 6 * e * e + (i - 1) + e * ((j - 1) + e * (k - 1));
        }
        params[static_cast<std::size_t>(index)] = glm::dvec3(i, j, k) / static_cast<double>(p);
      }
  if (serendipity)
  {
    params.resize(20);
  }
  return params;
}

std::vector<glm::dvec3> tetParameters(int p)
{
  const glm::dvec3 v[4] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  std::vector<glm::dvec3> params(v, v + 4);
  constexpr int kEdges[6][2] = { { 0, 1 }, { 1, 2 }, { 2, 0 }, { 0, 3 }, { 1, 3 }, { 2, 3 } };
  for (const auto& e : kEdges)
  {
    for (int q = 1; q < p; ++q)
    {
      params.push_back(v[e[0]] + (static_cast<double>(q) / p) * (v[e[1]] - v[e[0]]));
    }
  }
  if (p == 3)
  {
    // One node per face, in VTK's face order.
    constexpr int kFaces[4][3] = { { 0, 1, 3 }, { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 2 } };
    for (const auto& f : kFaces)
    {
      params.push_back((v[f[0]] + v[f[1]] + v[f[2]]) / 3.0);
    }
  }
  return params;
}

double cellSize(const ElementMesh& mesh, std::span<const std::uint32_t> cell)
{
  glm::dvec3 lo(std::numeric_limits<double>::infinity());
  glm::dvec3 hi(-std::numeric_limits<double>::infinity());
  for (const std::uint32_t v : cell)
  {
    lo = glm::min(lo, mesh.nodes[v]);
    hi = glm::max(hi, mesh.nodes[v]);
  }
  return glm::length(hi - lo);
}

double det(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c)
{
  return glm::dot(a, glm::cross(b, c));
}

/// A few numbers without allocating.
struct Samples
{
  std::array<double, 27> values{};
  int count = 0;
  void push_back(double v) { values[static_cast<std::size_t>(count++)] = v; }
  const double* begin() const { return values.data(); }
  const double* end() const { return values.data() + count; }
  double front() const { return values[0]; }
};

/// Jacobian determinants of the cell's geometry map at points that sample it: the corners of a
/// hexahedron (its corner tetrahedra), a 3 × 3 × 3 lattice of wedges, pyramids (just inside
/// their collapsed corners) and higher-order cells (inside the cube for tetrahedra, whose
/// collapsed map is singular on two faces).
Samples jacobianSamples(const ElementMesh& mesh,
  std::span<const std::uint32_t> cell,
  const detail::CellForm& form)
{
  Samples out;
  const auto x = [&](int m) { return mesh.nodes[cell[static_cast<std::size_t>(m)]]; };
  if (form.shape == detail::Shape::LinearTet)
  {
    out.push_back(det(x(1) - x(0), x(2) - x(0), x(3) - x(0)));
    return out;
  }
  if (form.shape == detail::Shape::Trilinear)
  {
    const auto& c = form.corners;
    glm::dvec3 corner[8];
    for (int i = 0; i < 8; ++i)
    {
      corner[i] = x(c[static_cast<std::size_t>(i)]);
    }
    const auto jacobianAt = [&](double r, double s, double t)
    {
      glm::dvec3 dr(0.0);
      glm::dvec3 ds(0.0);
      glm::dvec3 dt(0.0);
      for (int i = 0; i < 8; ++i)
      {
        const double wr = kCorner[i][0] != 0 ? r : 1.0 - r;
        const double ws = kCorner[i][1] != 0 ? s : 1.0 - s;
        const double wt = kCorner[i][2] != 0 ? t : 1.0 - t;
        dr += (kCorner[i][0] != 0 ? 1.0 : -1.0) * ws * wt * corner[i];
        ds += (kCorner[i][1] != 0 ? 1.0 : -1.0) * wr * wt * corner[i];
        dt += (kCorner[i][2] != 0 ? 1.0 : -1.0) * wr * ws * corner[i];
      }
      return det(dr, ds, dt);
    };
    // Collapsed corners (wedges, pyramids) have a singular map there: sample just inside.
    const bool collapsed = c[2] == c[3] || c[4] == c[5];
    if (!collapsed)
    {
      // At a corner the Jacobian's columns are the three edges leaving it (towards +r, +s,
      // +t): its corner tetrahedron.
      for (const auto& k : kCorner)
      {
        // VTK's corner index of the corner at bits (r, s, t).
        constexpr int kIndex[8] = { 0, 1, 3, 2, 4, 5, 7, 6 };
        const auto at = [&](int r, int s, int t) { return corner[kIndex[r + 2 * s + 4 * t]]; };
        const glm::dvec3 o = at(k[0], k[1], k[2]);
        const double sr = k[0] != 0 ? -1.0 : 1.0;
        const double ss = k[1] != 0 ? -1.0 : 1.0;
        const double st = k[2] != 0 ? -1.0 : 1.0;
        out.push_back(sr * ss * st *
          det(at(1 - k[0], k[1], k[2]) - o,
            at(k[0], 1 - k[1], k[2]) - o,
            at(k[0], k[1], 1 - k[2]) - o));
      }
      return out;
    }
    const double lo = collapsed ? 0.02 : 0.0;
    const double hi = collapsed ? 0.98 : 1.0;
    for (const double t : { lo, 0.5, hi })
      for (const double s : { lo, 0.5, hi })
        for (const double r : { lo, 0.5, hi })
          out.push_back(jacobianAt(r, s, t));
    return out;
  }
  const int p = form.degree;
  const int n = p + 1;
  std::array<double, detail::kMaxCoefficients> g[3]{};
  const int cube = n * n * n;
  if (form.shape == detail::Shape::Tensor)
  {
    for (int q = 0; q < cube; ++q)
      for (int m = 0; m < form.nodeCount; ++m)
      {
        const double w = form.cubeBernstein[static_cast<std::size_t>(q) * form.nodeCount + m];
        for (int a = 0; a < 3; ++a)
        {
          g[a][static_cast<std::size_t>(q)] += w * x(m)[a];
        }
      }
  }
  else
  {
    // In VTK's vertex order (the sign of the Jacobian is what matters, not the labelling).
    const std::vector<double>& toCube = detail::simplexToCube(p);
    const int count = detail::simplexCount(p);
    for (int m = 0; m < form.nodeCount; ++m)
    {
      const auto& b = form.bary[static_cast<std::size_t>(m)];
      const int l = detail::simplexIndex(p, b[1], b[2], b[3]);
      for (int q = 0; q < cube; ++q)
      {
        const double w = toCube[static_cast<std::size_t>(q) * count + l];
        for (int a = 0; a < 3; ++a)
        {
          g[a][static_cast<std::size_t>(q)] += w * x(m)[a];
        }
      }
    }
  }
  const bool simplex = form.shape == detail::Shape::Simplex;
  const double lo = simplex ? 0.05 : 0.0;
  const double hi = simplex ? 0.95 : 1.0;
  for (const double t : { lo, 0.5, hi })
    for (const double s : { lo, 0.5, hi })
      for (const double r : { lo, 0.5, hi })
      {
        const double at[3] = { r, s, t };
        glm::dvec3 rows[3];
        for (int a = 0; a < 3; ++a)
        {
          double gradient[3];
          detail::evalBernstein(g[a].data(), p, 3, at, gradient);
          rows[a] = glm::dvec3(gradient[0], gradient[1], gradient[2]);
        }
        // det of the matrix with rows ∇x, ∇y, ∇z equals det of its transpose.
        out.push_back(det(rows[0], rows[1], rows[2]));
      }
  return out;
}
} // namespace

std::string cellTypeName(int vtkType)
{
  switch (vtkType)
  {
    case static_cast<int>(CellType::Tetra):
      return "tetrahedron";
    case static_cast<int>(CellType::Hexahedron):
      return "hexahedron";
    case static_cast<int>(CellType::Wedge):
      return "wedge";
    case static_cast<int>(CellType::Pyramid):
      return "pyramid";
    case static_cast<int>(CellType::QuadraticTetra):
      return "quadratic tetrahedron";
    case static_cast<int>(CellType::QuadraticHexahedron):
      return "quadratic hexahedron";
    case static_cast<int>(CellType::TriquadraticHexahedron):
      return "triquadratic hexahedron";
    case static_cast<int>(CellType::LagrangeTetrahedron):
      return "Lagrange tetrahedron";
    case static_cast<int>(CellType::LagrangeHexahedron):
      return "Lagrange hexahedron";
    default:
      return "cell type " + std::to_string(vtkType);
  }
}

bool isSupportedCellType(int vtkType)
{
  switch (vtkType)
  {
    case 10:
    case 12:
    case 13:
    case 14:
    case 24:
    case 25:
    case 29:
    case 71:
    case 72:
      return true;
    default:
      return false;
  }
}

int cellOrder(CellType type, std::size_t nodeCount)
{
  switch (type)
  {
    case CellType::Tetra:
      return nodeCount == 4 ? 1 : 0;
    case CellType::Hexahedron:
      return nodeCount == 8 ? 1 : 0;
    case CellType::Wedge:
      return nodeCount == 6 ? 1 : 0;
    case CellType::Pyramid:
      return nodeCount == 5 ? 1 : 0;
    case CellType::QuadraticTetra:
      return nodeCount == 10 ? 2 : 0;
    case CellType::QuadraticHexahedron:
      return nodeCount == 20 ? 2 : 0;
    case CellType::TriquadraticHexahedron:
      return nodeCount == 27 ? 2 : 0;
    case CellType::LagrangeTetrahedron:
      for (int p = 1; p <= kMaxLagrangeOrder; ++p)
      {
        if (nodeCount == static_cast<std::size_t>((p + 1) * (p + 2) * (p + 3) / 6))
        {
          return p;
        }
      }
      return 0;
    case CellType::LagrangeHexahedron:
      for (int p = 1; p <= kMaxLagrangeOrder; ++p)
      {
        const int cube = (p + 1) * (p + 1) * (p + 1);
        if (nodeCount == static_cast<std::size_t>(cube))
        {
          return p;
        }
      }
      return 0;
  }
  return 0;
}

std::vector<glm::dvec3> cellNodeParameters(CellType type, int order)
{
  switch (type)
  {
    case CellType::Tetra:
      return tetParameters(1);
    case CellType::QuadraticTetra:
      return tetParameters(2);
    case CellType::LagrangeTetrahedron:
      return tetParameters(order);
    case CellType::Hexahedron:
      return hexParameters(1, false);
    case CellType::QuadraticHexahedron:
      return hexParameters(2, true);
    case CellType::TriquadraticHexahedron:
      return hexParameters(2, false);
    case CellType::LagrangeHexahedron:
      return hexParameters(order, false);
    case CellType::Wedge:
      return { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 }, { 0, 1, 1 } };
    case CellType::Pyramid:
      return { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  }
  return {};
}

namespace
{
/// The checks of one cell (validateField).
void checkCell(const ElementMesh& mesh, std::size_t c, const std::string& source)
{
  const int vtkType = static_cast<int>(mesh.types[c]);
  // The cell's name, for messages only (building it for every cell would cost more than the
  // checks).
  const auto name = [&]
  { return "cell " + std::to_string(c) + " (" + cellTypeName(vtkType) + ")"; };
  if (!isSupportedCellType(vtkType))
  {
    throw Error(source + ": " + name() + " is not a cell Follicle reads");
  }
  if (mesh.offsets[c + 1] < mesh.offsets[c])
  {
    throw Error(source + ": " + name() + " has a negative node count");
  }
  const std::span<const std::uint32_t> cell = mesh.cell(c);
  const int order = cellOrder(mesh.types[c], cell.size());
  if (order == 0)
  {
    throw Error(source + ": " + name() + " has " + std::to_string(cell.size()) +
      " nodes, which makes no such cell" +
      (mesh.types[c] == CellType::LagrangeHexahedron ||
            mesh.types[c] == CellType::LagrangeTetrahedron
          ? " of order 1 to " + std::to_string(kMaxLagrangeOrder)
          : std::string()));
  }
  for (const std::uint32_t v : cell)
  {
    if (v >= mesh.nodes.size())
    {
      throw Error(source + ": " + name() + " refers to node " + std::to_string(v) + " of " +
        std::to_string(mesh.nodes.size()));
    }
  }
  const Samples dets = jacobianSamples(mesh, cell, detail::cellForm(mesh.types[c], order));
  const double size = cellSize(mesh, cell);
  const double tolerance = 1e-12 * size * size * size;
  const bool positive = dets.front() > 0.0;
  for (const double d : dets)
  {
    if (!(std::abs(d) > tolerance) || (d > 0.0) != positive)
    {
      throw Error(source + ": " + name() +
        " is degenerate: its Jacobian vanishes or changes sign inside it (a flat, folded or "
        "collapsed element)");
    }
  }
}
} // namespace

void validateField(const ElementMesh& mesh, const std::string& source)
{
  if (mesh.values.size() != mesh.nodes.size())
  {
    throw Error(source + ": " + std::to_string(mesh.values.size()) + " values for " +
      std::to_string(mesh.nodes.size()) + " nodes");
  }
  if (mesh.nodes.size() > std::size_t{ 0x7fffffff })
  {
    throw Error(source + ": more than 2^31 nodes");
  }
  if (mesh.offsets.size() != mesh.types.size() + 1 || mesh.offsets.front() != 0 ||
    mesh.offsets.back() != mesh.connectivity.size())
  {
    throw Error(source + ": the cell offsets do not match the cells and their connectivity");
  }
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i)
  {
    const glm::dvec3& p = mesh.nodes[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    {
      throw Error(source + ": node " + std::to_string(i) + " has a non-finite coordinate");
    }
    if (!std::isfinite(mesh.values[i]))
    {
      throw Error(source + ": value " + std::to_string(i) + " is not finite");
    }
  }
  // Cells are checked in parallel blocks; the first bad cell (in order) is reported.
  const std::size_t cells = mesh.types.size();
  constexpr std::size_t kChunk = 8192;
  const std::size_t chunks = (cells + kChunk - 1) / kChunk;
  std::vector<std::string> failures(chunks);
  parallelFor(chunks,
    0,
    [&](std::size_t chunk)
    {
      try
      {
        const std::size_t end = std::min(cells, (chunk + 1) * kChunk);
        for (std::size_t c = chunk * kChunk; c < end; ++c)
        {
          checkCell(mesh, c, source);
        }
      }
      catch (const Error& e)
      {
        failures[chunk] = e.what();
      }
    });
  for (const std::string& failure : failures)
  {
    if (!failure.empty())
    {
      throw Error(failure);
    }
  }
}
} // namespace hair
