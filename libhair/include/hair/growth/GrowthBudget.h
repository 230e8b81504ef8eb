#pragma once
/**
 * @file GrowthBudget.h
 * @brief How many strands a style asks for, what growing them costs, and the limits on both.
 *
 * Checked before growing, so that a style asking for too much gets a warning (too many strands:
 * the density is scaled down to the cap) or a clear refusal (not enough memory), never a crash
 * or the machine swapping for an hour. The limits are documented in doc/LIMITS.md.
 */
#include "hair/growth/HairGrower.h"
#include "hair/style/Style.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace hair
{
/// Most map strands one style may grow (expected count); more are capped with a warning.
inline constexpr double kMaxStrandsPerStyle = 10'000'000.0;
/// Default memory a growth may plan to use: 24 GiB (and never more than the machine has).
inline constexpr std::uint64_t kDefaultGrowthMemoryLimit = std::uint64_t{ 24 } << 30;

/// What a growth will hold in memory, from the maps' expected strand count.
struct GrowthEstimate
{
  double expectedStrands = 0.0; ///< map strands (expectedStrandCount) plus single strands
  int nodesPerStrand = 0;
  /// Bytes of the Groom: nodes, colour, texel and length of every strand, plus per-tile slack.
  std::uint64_t groomBytes = 0;
  /// Bytes of the strands as VTK polylines (points, tangents, colours, parameters, cells), as
  /// written by `--out` and drawn by `--render`.
  std::uint64_t polylineBytes = 0;
  /// Bytes a render adds on top (the OpenGL buffers of the polylines; llvmpipe keeps them in RAM).
  std::uint64_t renderBytes = 0;

  /// groomBytes, plus polylineBytes when exporting or rendering, plus renderBytes when rendering.
  std::uint64_t totalBytes(bool polylines, bool render) const;
};

/// Bytes one strand of @p nodesPerStrand nodes takes in a Groom (its four arrays).
std::uint64_t groomBytesPerStrand(int nodesPerStrand);

/// Estimates the cost of `grower.grow()` for the style it references (cheap: one pass over the
/// faces' texels, no strand is grown).
GrowthEstimate estimateGrowth(const HairGrower& grower);

/// Physical memory of this machine in bytes (0 if unknown).
std::uint64_t physicalMemoryBytes();

/// What checkGrowthBudget did.
struct GrowthBudgetResult
{
  GrowthEstimate estimate; ///< after any cap
  bool capped = false;     ///< growth.maxDensity was scaled down to meet the strand cap
  float originalMaxDensity = 0.0f;
  std::string warning; ///< set when capped: say it to the user
};

/**
 * @brief Applies the strand cap and the memory limit before growing.
 *
 * When the maps ask for more than @p maxStrands map strands, @p style.growth.maxDensity (the
 * style @p grower references) is scaled down so the expected count is @p maxStrands, and a
 * warning says so. Then, if the estimate (groom, plus polylines when @p polylines, plus render
 * buffers when @p render) exceeds @p memoryLimit or, when known, the machine's physical memory,
 * throws hair::Error "<styleName>: growing N strands of K nodes needs about X GiB; the limit is
 * Y GiB (...)" before anything is allocated, leaving @p style as it was.
 */
GrowthBudgetResult checkGrowthBudget(const HairGrower& grower,
  Style& style,
  const std::string& styleName,
  bool polylines,
  bool render,
  std::uint64_t memoryLimit = kDefaultGrowthMemoryLimit,
  double maxStrands = kMaxStrandsPerStyle);
} // namespace hair
