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

namespace hair
{
struct IsosurfaceOptions
{
  /// Threads (0 = all cores). The result is bit-identical for any count.
  int threads = 0;
};

/// What the extraction found, for tests and the user.
struct IsosurfaceReport
{
  std::size_t activeCells = 0;    ///< cells the surface passes through
  std::size_t ambiguousFaces = 0; ///< faces decided by the asymptotic decider (counted per cell)
  std::size_t tunnels = 0;        ///< surface pieces joining two boundary loops in a cell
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
 * @brief Reads nothing, checks everything: the isosurface of whichever field @p volume holds.
 * @throws hair::Error naming volume.source when iso is not finite or is outside the field's
 * value range (the surface would be empty), or when the surface is empty.
 */
TriangleMesh extractIsosurface(const Volume& volume,
  float iso,
  const IsosurfaceOptions& options = {},
  IsosurfaceReport* report = nullptr);
} // namespace hair
