#pragma once
/**
 * @file ElementBlocks.h
 * @brief The tests' unstructured finite elements: blocks of cubes as hexahedra or tetrahedra of
 * any supported type and order, a mixed block (hexahedra, pyramids, tetrahedra, wedges side by
 * side), and an evaluator of each element's own interpolant written from the textbook bases
 * (tensor Lagrange, serendipity, Silvester's simplex basis), independent of libhair's Bernstein
 * forms, with the interpolant resampled finely on a regular grid as the truth to compare with.
 */
#include "hair/iso/ElementMesh.h"
#include "hair/iso/ScalarField.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numeric>
#include <vector>

namespace follicle::test
{
using hair::CellType;

inline bool isTetType(CellType type)
{
  return type == CellType::Tetra || type == CellType::QuadraticTetra ||
    type == CellType::LagrangeTetrahedron;
}

/// The order a block of @p type uses when the type has one (Lagrange cells take @p order).
inline int blockOrder(CellType type, int order)
{
  switch (type)
  {
    case CellType::Tetra:
    case CellType::Hexahedron:
      return 1;
    case CellType::QuadraticTetra:
    case CellType::QuadraticHexahedron:
    case CellType::TriquadraticHexahedron:
      return 2;
    default:
      return order;
  }
}

/// The six Kuhn tetrahedra of the unit cube (all share the diagonal (0,0,0)–(1,1,1); every
/// cube face is split along the diagonal from its lowest to its highest corner).
inline std::array<std::array<glm::ivec3, 4>, 6> kuhnTetrahedra()
{
  std::array<std::array<glm::ivec3, 4>, 6> tets{};
  std::array<int, 3> axes = { 0, 1, 2 };
  int t = 0;
  do
  {
    glm::ivec3 v(0);
    tets[static_cast<std::size_t>(t)][0] = v;
    for (int k = 0; k < 3; ++k)
    {
      v[axes[static_cast<std::size_t>(k)]] = 1;
      tets[static_cast<std::size_t>(t)][static_cast<std::size_t>(k + 1)] = v;
    }
    ++t;
  } while (std::next_permutation(axes.begin(), axes.end()));
  return tets;
}

/**
 * A block of nx × ny × nz cubes, each one element of @p type (hexahedral types) or six Kuhn
 * tetrahedra (tetrahedral types), at @p order for Lagrange types. Nodes sit on the lattice of
 * block coordinates q ∈ [0, nx] × [0, ny] × [0, nz] with step 1/order (unused lattice points
 * are nodes too); node positions are place(q), values value(q, node index). With @p periodic,
 * the last layer along z is the first (a closed ring: no nodes are made for it).
 */
inline hair::ElementMesh elementBlock(CellType type,
  int order,
  int nx,
  int ny,
  int nz,
  const std::function<glm::dvec3(const glm::dvec3&)>& place,
  const std::function<double(const glm::dvec3&, std::size_t)>& value,
  bool periodic = false)
{
  const int p = blockOrder(type, order);
  const int lx = nx * p + 1;
  const int ly = ny * p + 1;
  const int lz = periodic ? nz * p : nz * p + 1;
  hair::ElementMesh mesh;
  const auto id = [&](int i, int j, int k)
  { return static_cast<std::uint32_t>(i + lx * (j + ly * (k % lz))); };
  for (int k = 0; k < lz; ++k)
    for (int j = 0; j < ly; ++j)
      for (int i = 0; i < lx; ++i)
      {
        const glm::dvec3 q = glm::dvec3(i, j, k) / static_cast<double>(p);
        mesh.nodes.push_back(place(q));
        mesh.values.push_back(static_cast<float>(value(q, mesh.nodes.size() - 1)));
      }
  const std::vector<glm::dvec3> params = hair::cellNodeParameters(type, p);
  const auto kuhn = kuhnTetrahedra();
  std::vector<std::uint32_t> cell;
  for (int ez = 0; ez < nz; ++ez)
    for (int ey = 0; ey < ny; ++ey)
      for (int ex = 0; ex < nx; ++ex)
      {
        const glm::ivec3 origin(ex * p, ey * p, ez * p);
        if (!isTetType(type))
        {
          cell.clear();
          for (const glm::dvec3& r : params)
          {
            const glm::ivec3 l = origin + glm::ivec3(glm::round(r * static_cast<double>(p)));
            cell.push_back(id(l.x, l.y, l.z));
          }
          mesh.addCell(type, cell);
          continue;
        }
        for (const auto& tet : kuhn)
        {
          cell.clear();
          for (const glm::dvec3& r : params)
          {
            const double w[4] = { 1.0 - r.x - r.y - r.z, r.x, r.y, r.z };
            glm::dvec3 l(0.0);
            for (int v = 0; v < 4; ++v)
            {
              l += w[v] * glm::dvec3(tet[static_cast<std::size_t>(v)] * p);
            }
            const glm::ivec3 li = origin + glm::ivec3(glm::round(l));
            cell.push_back(id(li.x, li.y, li.z));
          }
          mesh.addCell(type, cell);
        }
      }
  return mesh;
}

// ---- The elements' own interpolants, from the textbook bases ------------------------------

/// 1D Lagrange basis polynomial i of degree p on equispaced nodes j/p at x.
inline double lagrange1D(int p, int i, double x)
{
  double v = 1.0;
  for (int j = 0; j <= p; ++j)
  {
    if (j != i)
    {
      v *= (x - static_cast<double>(j) / p) / (static_cast<double>(i - j) / p);
    }
  }
  return v;
}

/// Silvester's basis function of the simplex lattice node with integer barycentric index b
/// (summing to p) at barycentric coordinates l.
inline double silvester(int p, const std::array<int, 4>& b, const std::array<double, 4>& l)
{
  double v = 1.0;
  for (int k = 0; k < 4; ++k)
  {
    for (int j = 0; j < b[static_cast<std::size_t>(k)]; ++j)
    {
      v *= (p * l[static_cast<std::size_t>(k)] - j) / (j + 1);
    }
  }
  return v;
}

/// The shape functions of a cell of @p type and order at VTK parametric coordinates r.
inline std::vector<double> shapeFunctions(CellType type, int order, const glm::dvec3& r)
{
  // The node parameters, built once per type and order.
  thread_local std::vector<std::pair<std::pair<CellType, int>, std::vector<glm::dvec3>>> cache;
  const std::vector<glm::dvec3>* found = nullptr;
  for (const auto& [key, value] : cache)
  {
    if (key.first == type && key.second == order)
    {
      found = &value;
    }
  }
  if (found == nullptr)
  {
    cache.push_back({ { type, order }, hair::cellNodeParameters(type, order) });
    found = &cache.back().second;
  }
  const std::vector<glm::dvec3>& params = *found;
  std::vector<double> n(params.size(), 0.0);
  switch (type)
  {
    case CellType::Wedge:
    {
      const double w[3] = { 1.0 - r.x - r.y, r.x, r.y };
      for (int m = 0; m < 6; ++m)
      {
        n[static_cast<std::size_t>(m)] = w[m % 3] * (m < 3 ? 1.0 - r.z : r.z);
      }
      return n;
    }
    case CellType::Pyramid:
      n = { (1 - r.x) * (1 - r.y) * (1 - r.z),
        r.x * (1 - r.y) * (1 - r.z),
        r.x * r.y * (1 - r.z),
        (1 - r.x) * r.y * (1 - r.z),
        r.z };
      return n;
    case CellType::QuadraticHexahedron:
    {
      const double xi[3] = { 2 * r.x - 1, 2 * r.y - 1, 2 * r.z - 1 };
      for (std::size_t m = 0; m < 20; ++m)
      {
        const double qi[3] = { 2 * params[m].x - 1, 2 * params[m].y - 1, 2 * params[m].z - 1 };
        if (m < 8)
        {
          n[m] = 0.125 * (1 + xi[0] * qi[0]) * (1 + xi[1] * qi[1]) * (1 + xi[2] * qi[2]) *
            (xi[0] * qi[0] + xi[1] * qi[1] + xi[2] * qi[2] - 2);
        }
        else
        {
          double v = 0.25;
          for (int a = 0; a < 3; ++a)
          {
            v *= qi[a] == 0.0 ? 1 - xi[a] * xi[a] : 1 + xi[a] * qi[a];
          }
          n[m] = v;
        }
      }
      return n;
    }
    default:
      break;
  }
  const int p = order;
  if (isTetType(type))
  {
    const std::array<double, 4> l = { 1.0 - r.x - r.y - r.z, r.x, r.y, r.z };
    for (std::size_t m = 0; m < params.size(); ++m)
    {
      const glm::dvec3& q = params[m];
      const std::array<int, 4> b = { static_cast<int>(std::lround((1 - q.x - q.y - q.z) * p)),
        static_cast<int>(std::lround(q.x * p)),
        static_cast<int>(std::lround(q.y * p)),
        static_cast<int>(std::lround(q.z * p)) };
      n[m] = silvester(p, b, l);
    }
    return n;
  }
  for (std::size_t m = 0; m < params.size(); ++m)
  {
    const glm::ivec3 q(glm::round(params[m] * static_cast<double>(p)));
    n[m] = lagrange1D(p, q.x, r.x) * lagrange1D(p, q.y, r.y) * lagrange1D(p, q.z, r.z);
  }
  return n;
}

/// Value and position of cell @p c at parametric coordinates r.
inline std::pair<double, glm::dvec3> interpolate(const hair::ElementMesh& mesh,
  std::size_t c,
  const glm::dvec3& r)
{
  const auto cell = mesh.cell(c);
  const int order = hair::cellOrder(mesh.types[c], cell.size());
  const std::vector<double> n = shapeFunctions(mesh.types[c], order, r);
  double v = 0.0;
  glm::dvec3 x(0.0);
  for (std::size_t m = 0; m < n.size(); ++m)
  {
    v += n[m] * mesh.values[cell[m]];
    x += n[m] * mesh.nodes[cell[m]];
  }
  return { v, x };
}

/**
 * The interpolant of a block made by elementBlock (same type, order and sizes), resampled on a
 * regular grid of @p per samples per cube edge in block coordinates: the truth that Follicle's
 * extraction from the elements must match in topology. Each sample is evaluated in the element
 * holding it (for tetrahedra, the Kuhn tetrahedron its coordinates' order picks).
 */
inline hair::RegularGrid resampleBlock(const hair::ElementMesh& mesh,
  CellType type,
  int nx,
  int ny,
  int nz,
  int per)
{
  hair::RegularGrid grid;
  grid.dims = { nx * per + 1, ny * per + 1, nz * per + 1 };
  grid.spacing = glm::dvec3(1.0 / per);
  grid.values.resize(static_cast<std::size_t>(grid.dims[0]) * grid.dims[1] * grid.dims[2]);
  const int n[3] = { nx, ny, nz };
  const auto kuhn = kuhnTetrahedra();
  for (int k = 0; k < grid.dims[2]; ++k)
    for (int j = 0; j < grid.dims[1]; ++j)
      for (int i = 0; i < grid.dims[0]; ++i)
      {
        const glm::dvec3 q = grid.point(i, j, k);
        glm::ivec3 e;
        glm::dvec3 r;
        for (int a = 0; a < 3; ++a)
        {
          e[a] = std::min(static_cast<int>(std::floor(q[a])), n[a] - 1);
          r[a] = q[a] - e[a];
        }
        const std::size_t cube =
          static_cast<std::size_t>(e.x + nx * (e.y + ny * static_cast<std::size_t>(e.z)));
        double v = 0.0;
        if (!isTetType(type))
        {
          v = interpolate(mesh, cube, r).first;
        }
        else
        {
          // Kuhn tetrahedron σ holds the points with r[σ0] ≥ r[σ1] ≥ r[σ2].
          std::array<int, 3> axes = { 0, 1, 2 };
          std::sort(axes.begin(), axes.end(), [&](int a, int b) { return r[a] > r[b]; });
          std::size_t t = 0;
          for (; t < 6; ++t)
          {
            const auto& tet = kuhn[t];
            bool match = true;
            for (int s = 0; s < 3; ++s)
            {
              match = match &&
                tet[static_cast<std::size_t>(s + 1)][axes[static_cast<std::size_t>(s)]] == 1 &&
                (s == 0 ||
                  tet[static_cast<std::size_t>(s)][axes[static_cast<std::size_t>(s)]] == 0);
            }
            if (match)
            {
              break;
            }
          }
          // Barycentric coordinates in (0, e_σ0, e_σ0 + e_σ1, 1).
          const double a0 = r[axes[0]];
          const double a1 = r[axes[1]];
          const double a2 = r[axes[2]];
          const glm::dvec3 vtkParameter(a0 - a1, a1 - a2, a2);
          v = interpolate(mesh, 6 * cube + t, vtkParameter).first;
        }
        grid.values[grid.index(i, j, k)] = static_cast<float>(v);
      }
  return grid;
}
/**
 * A block of 7 × ny × nz unit cubes of every linear kind, so that each shares faces with the
 * others: along x, hexahedra | pyramids + tetrahedra | Kuhn tetrahedra | wedges | Kuhn
 * tetrahedra | pyramids + tetrahedra | hexahedra. A pyramid cube has a pyramid on the face that
 * meets the hexahedra (apex at the cube's centre) and its five other faces' pyramids split into
 * two tetrahedra each; wedge cubes are two prisms along x. Every square face split into
 * triangles is split along the diagonal from its lowest to its highest corner, so the triangles
 * of neighbouring cubes match. Node positions place(q), values value(q) at block coordinates q.
 */
inline hair::ElementMesh mixedBlock(int ny,
  int nz,
  const std::function<glm::dvec3(const glm::dvec3&)>& place,
  const std::function<double(const glm::dvec3&)>& value)
{
  const int nx = 7;
  hair::ElementMesh mesh;
  const auto node = [&](const glm::dvec3& q)
  {
    mesh.nodes.push_back(place(q));
    mesh.values.push_back(static_cast<float>(value(q)));
    return static_cast<std::uint32_t>(mesh.nodes.size() - 1);
  };
  std::vector<std::uint32_t> corners;
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        corners.push_back(node(glm::dvec3(i, j, k)));
  const auto id = [&](int i, int j, int k)
  { return corners[static_cast<std::size_t>(i + (nx + 1) * (j + (ny + 1) * k))]; };
  const auto kuhn = kuhnTetrahedra();
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
      {
        const auto c = [&](int a, int b, int d) { return id(i + a, j + b, k + d); };
        const int kind = i == 0 || i == 6 ? 0 : i == 1 || i == 5 ? 1 : i == 3 ? 3 : 2;
        if (kind == 0)
        {
          const std::uint32_t hex[8] = { c(0, 0, 0),
            c(1, 0, 0),
            c(1, 1, 0),
            c(0, 1, 0),
            c(0, 0, 1),
            c(1, 0, 1),
            c(1, 1, 1),
            c(0, 1, 1) };
          mesh.addCell(CellType::Hexahedron, hex);
        }
        else if (kind == 2)
        {
          for (const auto& tet : kuhn)
          {
            std::uint32_t t[4];
            for (int v = 0; v < 4; ++v)
            {
              const glm::ivec3& o = tet[static_cast<std::size_t>(v)];
              t[v] = c(o.x, o.y, o.z);
            }
            mesh.addCell(CellType::Tetra, t);
          }
        }
        else if (kind == 3)
        {
          // Two prisms along x over the triangles (y, z) = (0,0),(1,0),(1,1) and (0,0),(1,1),(0,1).
          const int tri[2][3][2] = { { { 0, 0 }, { 1, 0 }, { 1, 1 } },
            { { 0, 0 }, { 1, 1 }, { 0, 1 } } };
          for (const auto& t : tri)
          {
            const std::uint32_t wedge[6] = { c(0, t[0][0], t[0][1]),
              c(0, t[1][0], t[1][1]),
              c(0, t[2][0], t[2][1]),
              c(1, t[0][0], t[0][1]),
              c(1, t[1][0], t[1][1]),
              c(1, t[2][0], t[2][1]) };
            mesh.addCell(CellType::Wedge, wedge);
          }
        }
        else
        {
          const std::uint32_t centre = node(glm::dvec3(i + 0.5, j + 0.5, k + 0.5));
          const int base = i == 1 ? 0 : 1; // the x face meeting the hexahedra
          // The six faces as (axis, side); each face's corners counter-clockwise in its two
          // other axes, starting at its lowest corner.
          for (int axis = 0; axis < 3; ++axis)
            for (int side = 0; side < 2; ++side)
            {
              const int a1 = axis == 0 ? 1 : 0;
              const int a2 = axis == 2 ? 1 : 2;
              std::uint32_t quad[4];
              const int du[4] = { 0, 1, 1, 0 };
              const int dv[4] = { 0, 0, 1, 1 };
              for (int v = 0; v < 4; ++v)
              {
                int o[3];
                o[axis] = side;
                o[a1] = du[v];
                o[a2] = dv[v];
                quad[v] = c(o[0], o[1], o[2]);
              }
              if (axis == 0 && side == base)
              {
                const std::uint32_t pyramid[5] = { quad[0], quad[1], quad[2], quad[3], centre };
                mesh.addCell(CellType::Pyramid, pyramid);
                continue;
              }
              const std::uint32_t t1[4] = { quad[0], quad[1], quad[2], centre };
              const std::uint32_t t2[4] = { quad[0], quad[2], quad[3], centre };
              mesh.addCell(CellType::Tetra, t1);
              mesh.addCell(CellType::Tetra, t2);
            }
        }
      }
  return mesh;
}

/**
 * A block of tetrahedra made by elementBlock, its interpolant resampled on @p per samples per
 * cube edge as linear Kuhn tetrahedra (the finer Kuhn tetrahedra lie inside the coarse ones, so
 * the kinks between elements stay on the fine mesh's faces): the truth for tetrahedra, as
 * resampleBlock's regular grid is for hexahedra (whose diagonal necks a trilinear grid would
 * cut).
 */
inline hair::ElementMesh resampleTetBlock(const hair::ElementMesh& mesh,
  int nx,
  int ny,
  int nz,
  int per)
{
  const hair::RegularGrid grid = resampleBlock(mesh, CellType::Tetra, nx, ny, nz, per);
  return elementBlock(
    CellType::Tetra,
    1,
    nx * per,
    ny * per,
    nz * per,
    [&](const glm::dvec3& q) { return q / static_cast<double>(per); },
    [&](const glm::dvec3& q, std::size_t)
    {
      const glm::ivec3 i(glm::round(q));
      return static_cast<double>(grid.values[grid.index(i.x, i.y, i.z)]);
    });
}
} // namespace follicle::test
