#pragma once
/**
 * @file IsosurfaceCell.h
 * @brief The per-cell part of the isosurface extraction (private to libhair): the loops of edge
 * crossings a cell's faces make, and their grouping into surface pieces by the connectivity of
 * the trilinear interpolant's inside and outside regions.
 *
 * Corners, edges and parameters follow VTK's hexahedron: corner c at (r, s, t) = kCorner[c];
 * edge e joins kEdgeCorners[e][0] (lower parameters) to kEdgeCorners[e][1].
 */
#include "hair/iso/ScalarField.h"

#include <array>
#include <cstdint>

namespace hair::detail
{
inline constexpr const auto& kCorner = kHexCorners; // corner offsets (ScalarField.h)
inline constexpr int kEdgeCorners[12][2] = { { 0, 1 },
  { 1, 2 },
  { 3, 2 },
  { 0, 3 },
  { 4, 5 },
  { 5, 6 },
  { 7, 6 },
  { 4, 7 },
  { 0, 4 },
  { 1, 5 },
  { 3, 7 },
  { 2, 6 } };
/// Face corners counter-clockwise seen from outside the cube.
inline constexpr int kFaceCorners[6][4] = { { 0, 3, 2, 1 },
  { 4, 5, 6, 7 },
  { 0, 1, 5, 4 },
  { 2, 3, 7, 6 },
  { 3, 0, 4, 7 },
  { 1, 2, 6, 5 } };

/// The loops of one (case, face decisions) pair; a loop's edges run with the inside on the left
/// seen from outside the cell.
struct CellLoops
{
  std::uint8_t loopCount = 0;
  std::uint8_t begin[5] = {}; ///< loop l has edges[begin[l] .. begin[l + 1])
  std::uint8_t edges[12] = {};
  std::int8_t apex[4] = {}; ///< fan the loop from this position, or −1: fan from a centre
};

/// Bit f of ambiguousFaces(caseIndex) is set when face f has its inside corners on a diagonal.
std::uint8_t ambiguousFaces(int caseIndex);

/// The loops of @p caseIndex (bit c = corner c is inside) when bit f of @p insideJoined says
/// that face f joins its two inside corners (only the ambiguous faces' bits are read).
const CellLoops& cellLoops(int caseIndex, int insideJoined);

/**
 * Face decisions by the asymptotic decider on values relative to the isovalue (d ≥ 0 inside):
 * bit f set when the bilinear saddle of ambiguous face f is inside. It reads only the face's four
 * values and is symmetric in them, so both cells of a face decide alike.
 */
int decideFaces(const float d[8], int caseIndex);

/**
 * Groups the loops of a cell into surface pieces: piece[l] for loop l, numbered from 0 in the
 * order of first appearance; returns the number of pieces. Two loops are one piece when the
 * inside regions next to them are one connected region of the cell and so are the outside
 * regions (computed exactly from the trilinear function, slice by slice in t).
 */
int groupLoops(const float d[8],
  int caseIndex,
  int insideJoined,
  const CellLoops& loops,
  std::array<std::uint8_t, 4>& piece);
} // namespace hair::detail
