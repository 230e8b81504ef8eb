#pragma once
/**
 * @file ElementBasis.h
 * @brief How each cell type of an ElementMesh is extracted (private to libhair): its node
 * layout in VTK's order, and for higher-order cells the matrices that turn node values into
 * tensor-product Bernstein coefficients on the unit cube [0, 1]³.
 *
 * Linear cells are a tetrahedron (marching tetrahedra) or a trilinear hexahedron, wedges and
 * pyramids being hexahedra with collapsed corners: a wedge is the hexahedron (0, 1, 2, 2, 3, 4,
 * 5, 5), a pyramid (0, 1, 2, 3, 4, 4, 4, 4); the trilinear function on such a collapsed
 * hexahedron is exactly VTK's wedge and pyramid interpolant in world space.
 *
 * Higher-order hexahedra are polynomials of degree p in each parameter (serendipity
 * hexahedra too, whose space lies inside the triquadratic one). Higher-order tetrahedra, their
 * vertices sorted by node index (P0 < P1 < P2 < P3), are mapped from the cube by the collapsed
 * (Duffy) map u = r(1−s)(1−t), v = s(1−t), w = t (u, v, w the barycentric weights of P1, P2,
 * P3); a polynomial of total degree p becomes one of degree p in each of r, s, t. Each face of
 * the cube then maps onto a face of the tetrahedron in the same canonical way from both of its
 * tetrahedra (apex the face's highest node, first parameter from its lowest to its middle node),
 * so two tetrahedra sharing a face see the same parameter lattice on it.
 */
#include "hair/iso/ElementMesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace hair::detail
{
inline constexpr int kMaxDegree = kMaxLagrangeOrder;
inline constexpr int kMaxN = kMaxDegree + 1;
inline constexpr int kMaxCoefficients = kMaxN * kMaxN * kMaxN;

/// How a cell is extracted.
enum class Shape : std::uint8_t
{
  LinearTet, ///< marching tetrahedra
  Trilinear, ///< a (possibly collapsed) trilinear hexahedron
  Tensor,    ///< a hexahedron of degree p ≥ 2 in each parameter
  Simplex,   ///< a tetrahedron of total degree p ≥ 2, through the collapsed map
};

/// The layout of one cell type and order.
struct CellForm
{
  Shape shape = Shape::LinearTet;
  int degree = 1;
  int nodeCount = 0;
  /// Trilinear: hexahedron corner c is cell node corners[c].
  std::array<int, 8> corners{};
  /// Tensor: the cell node at lattice point (i, j, k) (index i + n(j + n k), n = degree + 1),
  /// −1 where the cell has none (the face and body centres of a serendipity hexahedron).
  std::vector<int> latticeNode;
  /// Tensor: node values → Bernstein coefficients, n³ × nodeCount, row-major.
  std::vector<double> cubeBernstein;
  /// Simplex: the barycentric index (weights of VTK vertices 0..3, summing to p) of each node.
  std::vector<std::array<int, 4>> bary;
};

/// The form of @p type at @p order (cellOrder's result); built once, thread-safe.
const CellForm& cellForm(CellType type, int order);

// ---- Bernstein polynomials ----------------------------------------------------------------

/// Equispaced values at i/p → Bernstein coefficients, (p+1)² row-major.
const std::vector<double>& bernsteinFromSamples(int p);

/// Simplex of degree p: canonical lattice index of (a, b, c) = weights of P1, P2, P3.
int simplexIndex(int p, int a, int b, int c);
/// Number of points of that lattice: (p+1)(p+2)(p+3)/6.
int simplexCount(int p);
/// Canonical simplex lattice values → cube Bernstein coefficients, n³ × simplexCount(p).
const std::vector<double>& simplexToCube(int p);

/// Triangle of degree p: canonical lattice index of (a, b) = weights of its middle and highest
/// node (the lowest has p − a − b).
int triangleIndex(int p, int a, int b);
int triangleCount(int p);
/// Canonical triangle lattice values → Bernstein coefficients on the collapsed square
/// (x, y) → weights (x(1−y), y), n² × triangleCount(p).
const std::vector<double>& triangleToSquare(int p);

/// Serendipity quadrilateral face: the centre value from the 4 corners and 4 mid-edge nodes.
double serendipityFaceCentre(const double corners[4], const double mids[4]);

/// Value and (optionally) gradient of the tensor Bernstein polynomial @p b of degree p in
/// each of @p dims parameters (1, 2 or 3) at @p x.
double evalBernstein(const double* b, int p, int dims, const double* x, double* gradient);

/// Splits the 3D Bernstein coefficients @p b of degree p at parameter 1/2 along @p axis into
/// the lower and upper halves (de Casteljau).
void splitBernstein(const double* b, int p, int axis, double* lower, double* upper);
} // namespace hair::detail
