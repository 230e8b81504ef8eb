#pragma once
/**
 * @file GroomQueries.h
 * @brief Small questions tests ask of a groom.
 */
#include "hair/growth/Groom.h"

#include <algorithm>
#include <cstddef>

namespace follicle::test
{
/// The lowest root of @p groom (on the head, the chin's: what the talking head's jaw moves).
inline float lowestRoot(const hair::Groom& groom)
{
  float lowest = 1e30f;
  const auto nodes = static_cast<std::size_t>(groom.nodesPerStrand());
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (std::size_t s = 0; s < tile.strandCount(); ++s)
    {
      lowest = std::min(lowest, tile.nodes[s * nodes].y);
    }
  }
  return lowest;
}
} // namespace follicle::test
