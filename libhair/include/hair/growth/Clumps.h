#pragma once
/**
 * @file Clumps.h
 * @brief Which clump a strand belongs to (the clump map of issue 15): cells of a jittered grid in
 * the placement map's texel space, each with one centre, keyed by the seed and the cell alone.
 *
 * A strand whose clump size (clump-map G × growth.max_clump_radius, object units) is r joins the
 * nearest centre of the grid whose cells are 2 r / s texels wide, s the surface's mean texel size
 * (object units per texel side, over the whole map): the Worley pattern of that grid. Each cell's
 * centre lies at a random point of it, drawn from the cell's own stream (seed, cell size, cell),
 * so a strand's clump depends on its position and the seed, never on which tile or thread grows
 * it; strands of equal size share a grid. Along a wrapping u the cells are widened a little, a
 * whole number of them round the map, so clumps cross the seam.
 */
#include <glm/vec2.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

namespace hair
{
/// A strand's clump: the centre strand it is drawn to (an index into the tile's centre strands)
/// and how far (0 free .. 1 its tip meets the centre strand's tip).
struct ClumpSeed
{
  float strength = 0.0f;
  std::uint32_t centre = 0;
};

/// The grid of one clump size over a map of @p width × @p height texels.
struct ClumpGrid
{
  float cellWidth = 1.0f;  ///< texels
  float cellHeight = 1.0f; ///< texels
  int cellsX = 1;
  int cellsY = 1;
  bool wrapsU = false;
  std::uint64_t key = 0; ///< the grid's stream: seed and cell size
};

/// One clump: its key (its centre strand's identity) and its centre in texel coordinates (x in
/// [0, width)).
struct ClumpCell
{
  std::uint64_t key = 0;
  glm::vec2 centre{ 0.0f };
};

/**
 * The grid of cells @p cellTexels wide (> 0) over @p width × @p height texels, keyed by
 * @p seed and the cell size's bits.
 */
ClumpGrid makeClumpGrid(float cellTexels, int width, int height, bool wrapsU, std::uint64_t seed);

/// The clump of the point @p texel (texel coordinates, x in [0, width)): the nearest of the
/// centres of its cell and the eight around it.
ClumpCell nearestClump(const ClumpGrid& grid, const glm::vec2& texel, int width);

/**
 * @class ClumpFinder
 * @brief nearestClump for many points in a row, with the last cell's nine candidate centres
 * kept (consecutive strands of a tile often share a cell) and the centres of the cells met
 * lately (a tile's strands come face by face, so they go back and forth between a few cells).
 * The same answers as nearestClump.
 */
class ClumpFinder
{
public:
  ClumpFinder(const ClumpGrid& grid, int width)
    : grid_(grid)
    , width_(width)
  {
  }
  ClumpCell find(const glm::vec2& texel);

private:
  struct Candidate
  {
    std::uint64_t key = 0;
    glm::vec2 unwrapped{ 0.0f }; ///< the centre where distances are measured (across the seam)
    float wrappedX = 0.0f;
  };
  /// One cell's key and its centre's place in it (its stream's first two values).
  struct CellCentre
  {
    std::int64_t cell = -1; ///< y × cellsX + x (x wrapped), or -1: the slot is empty
    std::uint64_t key = 0;
    float jitterX = 0.0f;
    float jitterY = 0.0f;
  };
  static constexpr std::size_t kCachedCells = 64;
  const CellCentre& cellCentre(int x, int y);
  ClumpGrid grid_;
  int width_ = 0;
  int cellX_ = -1;
  int cellY_ = -1;
  int count_ = 0;
  std::array<Candidate, 9> candidates_{};
  std::array<CellCentre, kCachedCells> cells_{};
};
} // namespace hair
