#include "hair/growth/Groom.h"

#include <cstring>

namespace hair
{
Groom::Groom(int nodesPerStrand, int tilesX, int tilesY, int tileSize)
  : nodesPerStrand_(nodesPerStrand)
  , tilesX_(tilesX)
  , tilesY_(tilesY)
  , tileSize_(tileSize)
  , tiles_(static_cast<std::size_t>(tilesX) * static_cast<std::size_t>(tilesY) + 1)
{
}

std::size_t Groom::strandCount() const
{
  std::size_t count = 0;
  for (const StrandTile& tile : tiles_)
  {
    count += tile.strandCount();
  }
  return count;
}

std::size_t Groom::memoryBytes() const
{
  std::size_t bytes = tiles_.capacity() * sizeof(StrandTile);
  for (const StrandTile& tile : tiles_)
  {
    bytes += tile.nodes.capacity() * sizeof(glm::vec3) +
      tile.colours.capacity() * sizeof(glm::vec3) + tile.texels.capacity() * sizeof(std::uint32_t) +
      tile.lengths.capacity() * sizeof(float) + tile.rootUvs.capacity() * sizeof(glm::vec2) +
      tile.widths.capacity() * sizeof(glm::vec2) + tile.clumps.capacity() * sizeof(std::uint64_t);
  }
  return bytes;
}

namespace
{
template<typename T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b)
{
  return a.size() == b.size() &&
    (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
} // namespace

bool Groom::identical(const Groom& other) const
{
  if (nodesPerStrand_ != other.nodesPerStrand_ || tiles_.size() != other.tiles_.size())
  {
    return false;
  }
  for (std::size_t i = 0; i < tiles_.size(); ++i)
  {
    const StrandTile& a = tiles_[i];
    const StrandTile& b = other.tiles_[i];
    if (!sameBits(a.nodes, b.nodes) || !sameBits(a.colours, b.colours) ||
      !sameBits(a.texels, b.texels) || !sameBits(a.lengths, b.lengths) ||
      !sameBits(a.rootUvs, b.rootUvs) || !sameBits(a.widths, b.widths) || a.clumps != b.clumps)
    {
      return false;
    }
  }
  return true;
}
} // namespace hair
