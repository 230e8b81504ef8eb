#pragma once
/**
 * @file Groom.h
 * @brief The grown strands, bucketed by tiles of placement-map texels.
 *
 * The texel is the unit of work: a tile holds every strand whose pore lies in its texels, in a
 * canonical order, so regrowing a tile alone gives exactly what a full regrow gives.
 */
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace hair
{
/// Strands of one tile, structure of arrays. Every strand has Groom::nodesPerStrand() nodes.
struct StrandTile
{
  std::vector<glm::vec3> nodes;      ///< (#strands × nodesPerStrand), root first
  std::vector<glm::vec3> colours;    ///< #strands, display RGB (sRGB) in [0, 1]
  std::vector<std::uint32_t> texels; ///< #strands, placement texel y * width + x
  std::vector<float> lengths;        ///< #strands, object-space length
  /// #strands, or empty when unknown (strands read from a file without them): each root's
  /// texture coordinates in [0, 1]² (u in [0, 1) where the mapping wraps), NaN for single
  /// strands, which sit at points, not on the map.
  std::vector<glm::vec2> rootUvs;
  /// #strands, or empty where the style has no thickness map: each strand's root width (object
  /// units) and its tip width as a share of the root width.
  std::vector<glm::vec2> widths;
  /// #strands, or empty where the style has no clump map: the key of each strand's clump (its
  /// centre strand's identity, the same in every tile), 0 for a strand in none.
  std::vector<std::uint64_t> clumps;
  std::uint64_t revision = 0; ///< bumped whenever the tile is regrown

  std::size_t strandCount() const { return colours.size(); }
  void clear()
  {
    nodes.clear();
    colours.clear();
    texels.clear();
    lengths.clear();
    rootUvs.clear();
    widths.clear();
    clumps.clear();
  }
};

/**
 * @class Groom
 * @brief All strands: tiles of tileSize × tileSize placement texels, then one tile of single
 * strands (texel index kSingleStrandTexel).
 */
class Groom
{
public:
  static constexpr std::uint32_t kSingleStrandTexel = 0xffffffffu;

  Groom() = default;
  Groom(int nodesPerStrand, int tilesX, int tilesY, int tileSize);

  int nodesPerStrand() const { return nodesPerStrand_; }
  int tilesX() const { return tilesX_; }
  int tilesY() const { return tilesY_; }
  int tileSize() const { return tileSize_; }
  /// Map tiles plus the single-strand tile (the last one).
  std::size_t tileCount() const { return tiles_.size(); }
  std::size_t singleStrandTileIndex() const { return tiles_.size() - 1; }
  const StrandTile& tile(std::size_t i) const { return tiles_[i]; }
  StrandTile& tile(std::size_t i) { return tiles_[i]; }
  std::span<const StrandTile> tiles() const { return tiles_; }

  std::size_t strandCount() const;
  std::size_t nodeCount() const
  {
    return strandCount() * static_cast<std::size_t>(nodesPerStrand_);
  }
  /// Bytes held by strand data (capacity, not size).
  std::size_t memoryBytes() const;

  /// Same strands, same order, bit for bit (revisions ignored).
  bool identical(const Groom& other) const;

private:
  int nodesPerStrand_ = 0;
  int tilesX_ = 0;
  int tilesY_ = 0;
  int tileSize_ = 16;
  std::vector<StrandTile> tiles_;
};
} // namespace hair
