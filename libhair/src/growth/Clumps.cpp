#include "hair/growth/Clumps.h"

#include "hair/core/Rng.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace hair
{
namespace
{
/// Keeps the clump streams apart from the pores' (which hash the seed with a texel index).
constexpr std::uint64_t kClumpStream = 0xC1A3B5D7E9F10000ull;
} // namespace

ClumpGrid makeClumpGrid(float cellTexels, int width, int height, bool wrapsU, std::uint64_t seed)
{
  ClumpGrid grid;
  const float cell = std::max(cellTexels, 1e-3f);
  const auto w = static_cast<float>(width);
  const auto h = static_cast<float>(height);
  grid.wrapsU = wrapsU;
  if (wrapsU)
  {
    grid.cellsX = std::max(1, static_cast<int>(std::lround(w / cell)));
    grid.cellWidth = w / static_cast<float>(grid.cellsX);
  }
  else
  {
    grid.cellsX = std::max(1, static_cast<int>(std::ceil(w / cell)));
    grid.cellWidth = cell;
  }
  grid.cellsY = std::max(1, static_cast<int>(std::ceil(h / cell)));
  grid.cellHeight = cell;
  grid.key = hashKey(hashKey(seed, kClumpStream), std::bit_cast<std::uint32_t>(cell));
  return grid;
}

ClumpCell nearestClump(const ClumpGrid& grid, const glm::vec2& texel, int width)
{
  return ClumpFinder(grid, width).find(texel);
}

const ClumpFinder::CellCentre& ClumpFinder::cellCentre(int x, int y)
{
  const std::int64_t cell = static_cast<std::int64_t>(y) * grid_.cellsX + x;
  CellCentre& slot = cells_[static_cast<std::size_t>(cell) % kCachedCells];
  if (slot.cell != cell)
  {
    slot.cell = cell;
    slot.key = hashKey(grid_.key, static_cast<std::uint64_t>(cell));
    KeyedRandom rng(slot.key);
    slot.jitterX = rng.uniform();
    slot.jitterY = rng.uniform();
  }
  return slot;
}

ClumpCell ClumpFinder::find(const glm::vec2& texel)
{
  const ClumpGrid& grid = grid_;
  const int cx =
    std::clamp(static_cast<int>(std::floor(texel.x / grid.cellWidth)), 0, grid.cellsX - 1);
  const int cy =
    std::clamp(static_cast<int>(std::floor(texel.y / grid.cellHeight)), 0, grid.cellsY - 1);
  if (cx != cellX_ || cy != cellY_)
  {
    cellX_ = cx;
    cellY_ = cy;
    count_ = 0;
    for (int dy = -1; dy <= 1; ++dy)
    {
      const int y = cy + dy;
      if (y < 0 || y >= grid.cellsY)
      {
        continue;
      }
      for (int dx = -1; dx <= 1; ++dx)
      {
        const int x = cx + dx; // unwrapped: distances are measured across the seam
        if (!grid.wrapsU && (x < 0 || x >= grid.cellsX))
        {
          continue;
        }
        const int wrapped = ((x % grid.cellsX) + grid.cellsX) % grid.cellsX;
        Candidate& c = candidates_[static_cast<std::size_t>(count_++)];
        const CellCentre& centre = cellCentre(wrapped, y);
        c.key = centre.key;
        const float jx = centre.jitterX;
        const float jy = centre.jitterY;
        c.unwrapped = glm::vec2((static_cast<float>(x) + jx) * grid.cellWidth,
          (static_cast<float>(y) + jy) * grid.cellHeight);
        c.wrappedX = static_cast<float>(wrapped) * grid.cellWidth + jx * grid.cellWidth;
      }
    }
  }
  ClumpCell best;
  float bestDistance = std::numeric_limits<float>::infinity();
  for (int i = 0; i < count_; ++i)
  {
    const Candidate& c = candidates_[static_cast<std::size_t>(i)];
    const glm::vec2 d = c.unwrapped - texel;
    const float distance = d.x * d.x + d.y * d.y;
    // Ties go to the lower key: the same clump whichever order the cells are visited in.
    if (distance < bestDistance || (distance == bestDistance && c.key < best.key))
    {
      bestDistance = distance;
      best.key = c.key;
      best.centre = glm::vec2(c.wrappedX, c.unwrapped.y);
    }
  }
  best.centre.x = std::min(best.centre.x, std::nextafter(static_cast<float>(width_), 0.0f));
  return best;
}
} // namespace hair
