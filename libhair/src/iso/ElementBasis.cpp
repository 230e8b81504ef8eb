/**
 * @file ElementBasis.cpp
 * @brief Node layouts of VTK's cell types and their Bernstein forms on the unit cube.
 */
#include "iso/ElementBasis.h"

#include "hair/core/Error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <utility>

namespace hair::detail
{
namespace
{
double binomial(int n, int k)
{
  double r = 1.0;
  for (int i = 1; i <= k; ++i)
  {
    r = r * (n - k + i) / i;
  }
  return r;
}

/// Inverts the n × n row-major matrix @p a (Gauss–Jordan with partial pivoting).
std::vector<double> inverse(std::vector<double> a, int n)
{
  std::vector<double> inv(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i)
  {
    inv[static_cast<std::size_t>(i) * n + i] = 1.0;
  }
  const auto at = [n](std::vector<double>& m, int r, int c) -> double&
  { return m[static_cast<std::size_t>(r) * n + c]; };
  for (int col = 0; col < n; ++col)
  {
    int pivot = col;
    for (int r = col + 1; r < n; ++r)
    {
      if (std::abs(at(a, r, col)) > std::abs(at(a, pivot, col)))
      {
        pivot = r;
      }
    }
    if (std::abs(at(a, pivot, col)) < 1e-14)
    {
      throw Error("internal error: singular interpolation matrix");
    }
    for (int c = 0; c < n; ++c)
    {
      std::swap(at(a, col, c), at(a, pivot, c));
      std::swap(at(inv, col, c), at(inv, pivot, c));
    }
    const double d = at(a, col, col);
    for (int c = 0; c < n; ++c)
    {
      at(a, col, c) /= d;
      at(inv, col, c) /= d;
    }
    for (int r = 0; r < n; ++r)
    {
      if (r == col)
      {
        continue;
      }
      const double f = at(a, r, col);
      if (f == 0.0)
      {
        continue;
      }
      for (int c = 0; c < n; ++c)
      {
        at(a, r, c) -= f * at(a, col, c);
        at(inv, r, c) -= f * at(inv, col, c);
      }
    }
  }
  return inv;
}

/// The 20 serendipity shape functions at parameter x ∈ [0, 1]³ (nodes in VTK's order).
std::array<double, 20> serendipityBasis(const std::array<double, 3>& x,
  const std::vector<glm::dvec3>& nodeParameters)
{
  std::array<double, 20> n{};
  const double xi[3] = { 2.0 * x[0] - 1.0, 2.0 * x[1] - 1.0, 2.0 * x[2] - 1.0 };
  for (int m = 0; m < 20; ++m)
  {
    const glm::dvec3& q = nodeParameters[static_cast<std::size_t>(m)];
    const double qi[3] = { 2.0 * q.x - 1.0, 2.0 * q.y - 1.0, 2.0 * q.z - 1.0 };
    if (m < 8)
    {
      n[static_cast<std::size_t>(m)] = 0.125 * (1.0 + xi[0] * qi[0]) * (1.0 + xi[1] * qi[1]) *
        (1.0 + xi[2] * qi[2]) * (xi[0] * qi[0] + xi[1] * qi[1] + xi[2] * qi[2] - 2.0);
    }
    else
    {
      double v = 0.25;
      for (int a = 0; a < 3; ++a)
      {
        v *= qi[a] == 0.0 ? 1.0 - xi[a] * xi[a] : 1.0 + xi[a] * qi[a];
      }
      n[static_cast<std::size_t>(m)] = v;
    }
  }
  return n;
}

/// Lagrange basis of total degree p on a lattice of @p dims-simplex points: coefficients of
/// monomials (rows: monomials, columns: nodes), monomial exponents in @p exponents.
struct SimplexBasis
{
  std::vector<std::array<int, 3>> exponents;
  std::vector<double> coefficients; // exponents.size() × nodes
  int size = 0;

  double eval(int node, const double* x) const
  {
    double v = 0.0;
    for (int m = 0; m < size; ++m)
    {
      double t = coefficients[static_cast<std::size_t>(m) * size + node];
      for (int a = 0; a < 3; ++a)
      {
        for (int e = 0; e < exponents[static_cast<std::size_t>(m)][a]; ++e)
        {
          t *= x[a];
        }
      }
      v += t;
    }
    return v;
  }
};

SimplexBasis simplexBasis(const std::vector<std::array<double, 3>>& points, int p, int dims)
{
  SimplexBasis basis;
  for (int c = 0; c <= (dims == 3 ? p : 0); ++c)
    for (int b = 0; b + c <= p; ++b)
      for (int a = 0; a + b + c <= p; ++a)
        basis.exponents.push_back({ a, b, c });
  basis.size = static_cast<int>(basis.exponents.size());
  if (basis.size != static_cast<int>(points.size()))
  {
    throw Error("internal error: simplex lattice size");
  }
  std::vector<double> v(static_cast<std::size_t>(basis.size) * basis.size);
  for (int node = 0; node < basis.size; ++node)
  {
    for (int m = 0; m < basis.size; ++m)
    {
      double t = 1.0;
      for (int a = 0; a < 3; ++a)
      {
        t *= std::pow(points[static_cast<std::size_t>(node)][a],
          basis.exponents[static_cast<std::size_t>(m)][a]);
      }
      v[static_cast<std::size_t>(node) * basis.size + m] = t;
    }
  }
  // V[node][mono] · C[mono][node'] = I: C = V⁻¹.
  basis.coefficients = inverse(std::move(v), basis.size);
  return basis;
}

/// Lattice values of a degree-p tensor polynomial at (i/p, ...) → Bernstein coefficients: the
/// matrix entry for coefficient q and lattice point l in @p dims dimensions.
double tensorEntry(int p, int dims, int q, int l)
{
  const std::vector<double>& minv = bernsteinFromSamples(p);
  const int n = p + 1;
  double w = 1.0;
  for (int d = 0; d < dims; ++d)
  {
    w *= minv[static_cast<std::size_t>(q % n) * n + static_cast<std::size_t>(l % n)];
    q /= n;
    l /= n;
  }
  return w;
}

CellForm buildForm(CellType type, int order)
{
  CellForm form;
  form.degree = order;
  const std::vector<glm::dvec3> params = cellNodeParameters(type, order);
  form.nodeCount = static_cast<int>(params.size());
  switch (type)
  {
    case CellType::Tetra:
      form.shape = Shape::LinearTet;
      return form;
    case CellType::Hexahedron:
      form.shape = Shape::Trilinear;
      form.corners = { 0, 1, 2, 3, 4, 5, 6, 7 };
      return form;
    case CellType::Wedge:
      form.shape = Shape::Trilinear;
      form.corners = { 0, 1, 2, 2, 3, 4, 5, 5 };
      return form;
    case CellType::Pyramid:
      form.shape = Shape::Trilinear;
      form.corners = { 0, 1, 2, 3, 4, 4, 4, 4 };
      return form;
    case CellType::LagrangeHexahedron:
      if (order == 1)
      {
        form.shape = Shape::Trilinear;
        form.corners = { 0, 1, 2, 3, 4, 5, 6, 7 };
        return form;
      }
      break;
    case CellType::LagrangeTetrahedron:
      if (order == 1)
      {
        form.shape = Shape::LinearTet;
        return form;
      }
      break;
    default:
      break;
  }
  const int p = order;
  const int n = p + 1;
  const bool tet = type == CellType::QuadraticTetra || type == CellType::LagrangeTetrahedron;
  if (tet)
  {
    form.shape = Shape::Simplex;
    for (const glm::dvec3& q : params)
    {
      const double w[4] = { 1.0 - q.x - q.y - q.z, q.x, q.y, q.z };
      std::array<int, 4> b{};
      for (int a = 0; a < 4; ++a)
      {
        b[static_cast<std::size_t>(a)] = static_cast<int>(std::lround(w[a] * p));
      }
      form.bary.push_back(b);
    }
    return form;
  }
  form.shape = Shape::Tensor;
  const int cube = n * n * n;
  form.latticeNode.assign(static_cast<std::size_t>(cube), -1);
  for (int m = 0; m < form.nodeCount; ++m)
  {
    const glm::dvec3& q = params[static_cast<std::size_t>(m)];
    const int i = static_cast<int>(std::lround(q.x * p));
    const int j = static_cast<int>(std::lround(q.y * p));
    const int k = static_cast<int>(std::lround(q.z * p));
    const int index = i + n * (j + n * k);
    form.latticeNode[static_cast<std::size_t>(index)] = m;
  }
  // Lattice values as combinations of the node values: the nodes themselves, or (serendipity)
  // the shape functions at the missing lattice points.
  std::vector<double> lattice(static_cast<std::size_t>(cube) * form.nodeCount, 0.0);
  for (int l = 0; l < cube; ++l)
  {
    const int node = form.latticeNode[static_cast<std::size_t>(l)];
    if (node >= 0)
    {
      lattice[static_cast<std::size_t>(l) * form.nodeCount + node] = 1.0;
      continue;
    }
    const int layer = l / (n * n); // the lattice index along z (integer division)
    const std::array<double, 3> x = { static_cast<double>(l % n) / p,
      static_cast<double>((l / n) % n) / p,
      static_cast<double>(layer) / p };
    const std::array<double, 20> s = serendipityBasis(x, params);
    for (int m = 0; m < 20; ++m)
    {
      lattice[static_cast<std::size_t>(l) * form.nodeCount + m] = s[static_cast<std::size_t>(m)];
    }
  }
  form.cubeBernstein.assign(static_cast<std::size_t>(cube) * form.nodeCount, 0.0);
  for (int q = 0; q < cube; ++q)
  {
    for (int l = 0; l < cube; ++l)
    {
      const double w = tensorEntry(p, 3, q, l);
      if (w == 0.0)
      {
        continue;
      }
      for (int m = 0; m < form.nodeCount; ++m)
      {
        form.cubeBernstein[static_cast<std::size_t>(q) * form.nodeCount + m] +=
          w * lattice[static_cast<std::size_t>(l) * form.nodeCount + m];
      }
    }
  }
  return form;
}

template<class Build>
const std::vector<double>& cached(std::map<int, std::vector<double>>& cache, int p, Build build)
{
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(p);
  if (it == cache.end())
  {
    it = cache.emplace(p, build()).first;
  }
  return it->second;
}
} // namespace

const CellForm& cellForm(CellType type, int order)
{
  // Every type and order, built once: lookups take no lock.
  struct Table
  {
    CellForm forms[9][kMaxDegree + 1];
    Table()
    {
      const CellType types[9] = { CellType::Tetra,
        CellType::Hexahedron,
        CellType::Wedge,
        CellType::Pyramid,
        CellType::QuadraticTetra,
        CellType::QuadraticHexahedron,
        CellType::TriquadraticHexahedron,
        CellType::LagrangeTetrahedron,
        CellType::LagrangeHexahedron };
      for (int t = 0; t < 9; ++t)
      {
        for (int o = 1; o <= kMaxDegree; ++o)
        {
          const bool lagrange =
            types[t] == CellType::LagrangeTetrahedron || types[t] == CellType::LagrangeHexahedron;
          const int natural =
            cellOrder(types[t], cellNodeParameters(types[t], lagrange ? o : 1).size());
          if (lagrange || o == natural)
          {
            forms[t][o] = buildForm(types[t], lagrange ? o : natural);
          }
        }
      }
    }
  };
  static const Table table;
  int t = 0;
  switch (type)
  {
    case CellType::Tetra:
      t = 0;
      break;
    case CellType::Hexahedron:
      t = 1;
      break;
    case CellType::Wedge:
      t = 2;
      break;
    case CellType::Pyramid:
      t = 3;
      break;
    case CellType::QuadraticTetra:
      t = 4;
      break;
    case CellType::QuadraticHexahedron:
      t = 5;
      break;
    case CellType::TriquadraticHexahedron:
      t = 6;
      break;
    case CellType::LagrangeTetrahedron:
      t = 7;
      break;
    case CellType::LagrangeHexahedron:
      t = 8;
      break;
  }
  return table.forms[t][std::clamp(order, 1, kMaxDegree)];
}

const std::vector<double>& bernsteinFromSamples(int p)
{
  static std::map<int, std::vector<double>> cache;
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(p);
  if (it == cache.end())
  {
    const int n = p + 1;
    std::vector<double> m(static_cast<std::size_t>(n) * n);
    for (int a = 0; a < n; ++a)
    {
      const double x = static_cast<double>(a) / p;
      for (int b = 0; b < n; ++b)
      {
        m[static_cast<std::size_t>(a) * n + b] =
          binomial(p, b) * std::pow(x, b) * std::pow(1.0 - x, p - b);
      }
    }
    it = cache.emplace(p, inverse(std::move(m), n)).first;
  }
  return it->second;
}

int simplexCount(int p)
{
  return (p + 1) * (p + 2) * (p + 3) / 6;
}

int simplexIndex(int p, int a, int b, int c)
{
  // Enumeration: c outermost, then b, then a.
  int index = 0;
  for (int cc = 0; cc < c; ++cc)
  {
    const int q = p - cc;
    index += (q + 1) * (q + 2) / 2;
  }
  const int q = p - c;
  for (int bb = 0; bb < b; ++bb)
  {
    index += q - bb + 1;
  }
  return index + a;
}

int triangleCount(int p)
{
  return (p + 1) * (p + 2) / 2;
}

int triangleIndex(int p, int a, int b)
{
  int index = 0;
  for (int bb = 0; bb < b; ++bb)
  {
    index += p - bb + 1;
  }
  return index + a;
}

const std::vector<double>& simplexToCube(int p)
{
  static std::map<int, std::vector<double>> cache;
  return cached(cache,
    p,
    [p]
    {
      std::vector<std::array<double, 3>> points;
      for (int c = 0; c <= p; ++c)
        for (int b = 0; b + c <= p; ++b)
          for (int a = 0; a + b + c <= p; ++a)
            points.push_back({ double(a) / p, double(b) / p, double(c) / p });
      const SimplexBasis basis = simplexBasis(points, p, 3);
      const int n = p + 1;
      const int cube = n * n * n;
      const int count = simplexCount(p);
      // The polynomial on the cube at its lattice, through the collapsed map.
      std::vector<double> lattice(static_cast<std::size_t>(cube) * count);
      for (int l = 0; l < cube; ++l)
      {
        const double r = static_cast<double>(l % n) / p;
        const double s = static_cast<double>((l / n) % n) / p;
        const int layer = l / (n * n); // the lattice index along t (integer division)
        const double t = static_cast<double>(layer) / p;
        const double x[3] = { r * (1.0 - s) * (1.0 - t), s * (1.0 - t), t };
        for (int m = 0; m < count; ++m)
        {
          lattice[static_cast<std::size_t>(l) * count + m] = basis.eval(m, x);
        }
      }
      std::vector<double> out(static_cast<std::size_t>(cube) * count, 0.0);
      for (int q = 0; q < cube; ++q)
        for (int l = 0; l < cube; ++l)
        {
          const double w = tensorEntry(p, 3, q, l);
          for (int m = 0; m < count && w != 0.0; ++m)
          {
            out[static_cast<std::size_t>(q) * count + m] +=
              w * lattice[static_cast<std::size_t>(l) * count + m];
          }
        }
      return out;
    });
}

const std::vector<double>& triangleToSquare(int p)
{
  static std::map<int, std::vector<double>> cache;
  return cached(cache,
    p,
    [p]
    {
      std::vector<std::array<double, 3>> points;
      for (int b = 0; b <= p; ++b)
        for (int a = 0; a + b <= p; ++a)
          points.push_back({ double(a) / p, double(b) / p, 0.0 });
      const SimplexBasis basis = simplexBasis(points, p, 2);
      const int n = p + 1;
      const int square = n * n;
      const int count = triangleCount(p);
      std::vector<double> lattice(static_cast<std::size_t>(square) * count);
      for (int l = 0; l < square; ++l)
      {
        const double u = static_cast<double>(l % n) / p;
        const int row = l / n; // the lattice index along v (integer division)
        const double v = static_cast<double>(row) / p;
        const double x[3] = { u * (1.0 - v), v, 0.0 };
        for (int m = 0; m < count; ++m)
        {
          lattice[static_cast<std::size_t>(l) * count + m] = basis.eval(m, x);
        }
      }
      std::vector<double> out(static_cast<std::size_t>(square) * count, 0.0);
      for (int q = 0; q < square; ++q)
        for (int l = 0; l < square; ++l)
        {
          const double w = tensorEntry(p, 2, q, l);
          for (int m = 0; m < count && w != 0.0; ++m)
          {
            out[static_cast<std::size_t>(q) * count + m] +=
              w * lattice[static_cast<std::size_t>(l) * count + m];
          }
        }
      return out;
    });
}

double serendipityFaceCentre(const double corners[4], const double mids[4])
{
  return -0.25 * (corners[0] + corners[1] + corners[2] + corners[3]) +
    0.5 * (mids[0] + mids[1] + mids[2] + mids[3]);
}

double evalBernstein(const double* b, int p, int dims, const double* x, double* gradient)
{
  static constexpr double kBinomial[kMaxN][kMaxN] = {
    { 1, 0, 0, 0 }, { 1, 1, 0, 0 }, { 1, 2, 1, 0 }, { 1, 3, 3, 1 }
  };
  const int n = p + 1;
  double basis[3][kMaxN];
  double derivative[3][kMaxN];
  for (int d = 0; d < dims; ++d)
  {
    const double t = x[d];
    const double u = 1.0 - t;
    double tp[kMaxN];
    double up[kMaxN];
    tp[0] = 1.0;
    up[0] = 1.0;
    for (int i = 1; i < n; ++i)
    {
      tp[i] = tp[i - 1] * t;
      up[i] = up[i - 1] * u;
    }
    // B_i^p(t) and its derivative p (B_{i-1}^{p-1} − B_i^{p-1}).
    double lower[kMaxN] = {};
    for (int i = 0; i < p; ++i)
    {
      lower[i] = kBinomial[p - 1][i] * tp[i] * up[p - 1 - i];
    }
    for (int i = 0; i < n; ++i)
    {
      basis[d][i] = kBinomial[p][i] * tp[i] * up[p - i];
      derivative[d][i] = p * ((i > 0 ? lower[i - 1] : 0.0) - (i < p ? lower[i] : 0.0));
    }
  }
  double value = 0.0;
  double g[3] = { 0.0, 0.0, 0.0 };
  if (dims == 1)
  {
    for (int i = 0; i < n; ++i)
    {
      value += b[i] * basis[0][i];
      g[0] += b[i] * derivative[0][i];
    }
  }
  else if (dims == 2)
  {
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double c = b[i + n * j];
        value += c * basis[0][i] * basis[1][j];
        g[0] += c * derivative[0][i] * basis[1][j];
        g[1] += c * basis[0][i] * derivative[1][j];
      }
  }
  else
  {
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
          const double c = b[i + n * (j + n * k)];
          value += c * basis[0][i] * basis[1][j] * basis[2][k];
          g[0] += c * derivative[0][i] * basis[1][j] * basis[2][k];
          g[1] += c * basis[0][i] * derivative[1][j] * basis[2][k];
          g[2] += c * basis[0][i] * basis[1][j] * derivative[2][k];
        }
  }
  if (gradient != nullptr)
  {
    for (int d = 0; d < dims; ++d)
    {
      gradient[d] = g[d];
    }
  }
  return value;
}

void splitBernstein(const double* b, int p, int axis, double* lower, double* upper)
{
  const int n = p + 1;
  const int stride = axis == 0 ? 1 : axis == 1 ? n : n * n;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      // The line along axis through the other two indices (j, k).
      int base = 0;
      if (axis == 0)
      {
        base = n * (j + n * k);
      }
      else if (axis == 1)
      {
        base = j + n * n * k;
      }
      else
      {
        base = j + n * k;
      }
      double c[kMaxN];
      for (int i = 0; i < n; ++i)
      {
        c[i] = b[base + i * stride];
      }
      lower[base] = c[0];
      upper[base + p * stride] = c[p];
      for (int r = 1; r <= p; ++r)
      {
        for (int i = 0; i + r <= p; ++i)
        {
          c[i] = 0.5 * (c[i] + c[i + 1]);
        }
        lower[base + r * stride] = c[0];
        upper[base + (p - r) * stride] = c[p - r];
      }
    }
  }
}
} // namespace hair::detail
