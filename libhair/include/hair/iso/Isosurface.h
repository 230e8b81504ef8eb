#pragma once
/**
 * @file Isosurface.h
 * @brief Topologically correct, watertight isosurfaces of trilinear elements (after Wünsche &
 * Lin): Marching Cubes on each element's own parameter cube, its face and interior ambiguities
 * resolved by the trilinear interpolant, mapped to world space by the element's geometry.
 */
#include "hair/iso/ScalarField.h"
#include "hair/surface/TriangleMesh.h"

#include <cstddef>
#include <vector>

namespace hair
{
struct IsosurfaceOptions
{
  /// Threads (0 = all cores). The result is bit-identical for any count.
  int threads = 0;
  /// Element meshes: a second point field (one value per node) interpolated at every vertex
  /// into IsosurfaceReport::carried, e.g. to colour the surface; nullptr for none.
  const std::vector<float>* carry = nullptr;
  /// Higher-order elements: the deepest subdivision of an element's parameter cube (2^depth
  /// sub-cells along each axis) before a sub-cell whose topology is still undecided is
  /// extracted from its corner values alone (counted in undecidedCells).
  int maxDepth = 5;
  /// Higher-order elements: sub-cells at least this deep (2^depth along each axis) however
  /// simple the field, so that the triangles follow the curved element and its curved field.
  int minDepth = 2;
};

/// What the extraction found, for tests and the user.
struct IsosurfaceReport
{
  std::size_t activeCells = 0;    ///< cells (sub-cells of higher-order elements) with surface
  std::size_t ambiguousFaces = 0; ///< faces decided by the asymptotic decider (counted per cell)
  std::size_t tunnels = 0;        ///< surface pieces joining two boundary loops in a cell
  std::size_t elements = 0;       ///< element meshes: elements the surface passes through
  std::size_t higherOrderElements = 0; ///< of those, higher-order ones (subdivided)
  std::size_t undecidedCells = 0;      ///< sub-cells at maxDepth whose topology was not decided
  int deepestLevel = 0;                ///< the deepest subdivision an element needed
  std::size_t patchedFaces = 0;        ///< element faces whose curve came from a finer neighbour
  std::size_t brokenPatches = 0;       ///< of those, curves that could not be followed (see .cpp)
  std::vector<float> carried;          ///< the carried field at every vertex (options.carry)
};

/**
 * @brief The isosurface f = @p iso of the trilinear interpolant of @p grid.
 *
 * Values ≥ iso count as inside (above), so a value equal to iso never makes a degenerate case.
 * Per cell, the edge crossings are joined on each face by the asymptotic decider (which depends
 * only on the face's four values, so both cells of a face agree) and the loops so formed are
 * grouped into surface pieces by the connectivity of the cell's inside and outside regions,
 * computed exactly from the trilinear function (its interior saddles). A piece with one loop is
 * a disc, with two a tube (tunnel). Every edge of the result inside the domain has exactly two
 * triangles; edges on the grid's boundary have one.
 *
 * Output: positions and unit normals #V (normals from the field gradient, pointing towards
 * lower values, i.e. outward from the inside region); faces #F wound counter-clockwise seen from
 * the lower values. Vertices are the edge crossings, plus a centre (pulled onto the surface) for
 * a loop that cannot be fanned from one of its crossings, and a ring for each tunnel. No UVs.
 * Empty when iso is outside the values.
 * @throws hair::Error when the grid's sizes do not match or a value is not finite.
 */
TriangleMesh extractIsosurface(const RegularGrid& grid,
  float iso,
  const IsosurfaceOptions& options = {},
  IsosurfaceReport* report = nullptr);

/**
 * @brief The isosurface of the trilinear interpolant of each hexahedral element, extracted in the
 * element's parameter space and mapped to world space by its trilinear geometry map; normals are
 * the parameter-space gradient mapped through the inverse transposed Jacobian; every loop of four
 * or more crossings is fanned from its centre, so the surface follows the curved element. Edges
 * shared by elements (same two node indices) share their vertices, so the surface is watertight
 * across elements. Runs on one thread (options.threads is not used yet); otherwise as for the
 * regular grid.
 */
TriangleMesh extractIsosurface(const HexMesh& mesh,
  float iso,
  const IsosurfaceOptions& options = {},
  IsosurfaceReport* report = nullptr);

/**
 * @brief The isosurface of unstructured finite elements (ElementMesh.h), each extracted with the
 * topology of its own interpolant.
 *
 * Linear cells: tetrahedra by marching tetrahedra (their field is linear, so there is no
 * ambiguity); hexahedra, wedges and pyramids as (collapsed) trilinear hexahedra, exactly as the
 * regular grid and HexMesh are: the asymptotic decider on every quadrilateral face, so a face
 * shared by a hexahedron and a wedge or pyramid is cut alike from both sides.
 *
 * Higher-order cells, in the element's parameter cube (tetrahedra through the collapsed map):
 * the field's Bernstein coefficients are subdivided uniformly, 2^d sub-cells along each axis,
 * d the smallest depth at which every sub-cell the surface may cross has its topology decided:
 * along each edge the field is monotone or of one sign (at most one crossing), on each face it
 * is monotone along one of the face's directions or of one sign (one arc or none), and in the
 * sub-cell it is monotone along one axis (the surface is a graph over the other two, so each
 * loop of crossings bounds one disc). Crossings are the true roots of the polynomial on the
 * sub-cell edges; each loop is fanned from a centre placed on the level set by Newton steps in
 * parameter space; all are mapped through the element's own geometry. Everything that lies on
 * an element's face or edge is computed from that face's or edge's nodes alone, in a frame
 * both elements agree on, and where the two elements of a face subdivided to different depths,
 * the coarser one takes the finer one's vertices along the face: shared faces give identical
 * vertices on both sides. Conforming meshes give watertight, manifold, oriented surfaces.
 *
 * Runs on options.threads threads; the result is bit-identical for any count.
 * @throws hair::Error as validateField(ElementMesh) does, naming "element mesh".
 */
TriangleMesh extractIsosurface(const ElementMesh& mesh,
  float iso,
  const IsosurfaceOptions& options = {},
  IsosurfaceReport* report = nullptr);

/**
 * @brief Reads nothing, checks everything: the isosurface of whichever field @p volume holds.
 * @throws hair::Error naming volume.source when iso is not finite or is outside the field's
 * value range (the surface would be empty), or when the surface is empty.
 */
TriangleMesh extractIsosurface(const Volume& volume,
  float iso,
  const IsosurfaceOptions& options = {},
  IsosurfaceReport* report = nullptr);
} // namespace hair
