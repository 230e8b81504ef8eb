#include "hair/growth/GrowthBudget.h"

#include "hair/core/Error.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hair
{
namespace
{
constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;

std::string gibibytes(std::uint64_t bytes)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f GiB", static_cast<double>(bytes) / kGiB);
  return text;
}

std::string count(double n)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.0f", n);
  return text;
}

std::uint64_t bytesFor(double strands, std::uint64_t perStrand)
{
  return static_cast<std::uint64_t>(std::ceil(strands * static_cast<double>(perStrand)));
}
} // namespace

std::uint64_t GrowthEstimate::totalBytes(bool polylines, bool render) const
{
  return groomBytes + (polylines || render ? polylineBytes : 0) + (render ? renderBytes : 0);
}

std::uint64_t groomBytesPerStrand(int nodesPerStrand)
{
  // nodes (vec3 each), colour (vec3), texel (uint32), length (float); tiles trim their vectors
  // to within 25 % of their size, so allow a quarter more.
  const std::uint64_t exact = 12u * static_cast<std::uint64_t>(nodesPerStrand) + 12u + 4u + 4u;
  return exact + exact / 4;
}

GrowthEstimate estimateGrowth(const HairGrower& grower)
{
  GrowthEstimate e;
  const Style& style = grower.style();
  e.nodesPerStrand = style.growth.segments + 1;
  e.expectedStrands =
    grower.expectedStrandCount() + static_cast<double>(style.singleStrands.size());
  const auto nodes = static_cast<std::uint64_t>(e.nodesPerStrand);
  e.groomBytes = bytesFor(e.expectedStrands, groomBytesPerStrand(e.nodesPerStrand));
  // Per node: point (12), tangent (12), colour (4), parameter (4), connectivity (8); per strand:
  // offset (8) and strand id (8).
  e.polylineBytes = bytesFor(e.expectedStrands, 40u * nodes + 16u);
  // OpenGL vertex buffers: position, tangent, colour, parameter per node, and the index buffer.
  e.renderBytes = bytesFor(e.expectedStrands, 40u * nodes);
  return e;
}

std::uint64_t physicalMemoryBytes()
{
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long pageSize = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || pageSize <= 0)
  {
    return 0;
  }
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize);
}

GrowthBudgetResult checkGrowthBudget(const HairGrower& grower,
  Style& style,
  const std::string& styleName,
  bool polylines,
  bool render,
  std::uint64_t memoryLimit,
  double maxStrands)
{
  if (&grower.style() != &style)
  {
    throw Error(styleName + ": checkGrowthBudget needs the style the grower references");
  }
  GrowthBudgetResult result;
  result.originalMaxDensity = style.growth.maxDensity;
  result.estimate = estimateGrowth(grower);
  const auto single = static_cast<double>(style.singleStrands.size());
  const double mapStrands = result.estimate.expectedStrands - single;
  float cappedDensity = style.growth.maxDensity;
  if (mapStrands > maxStrands && mapStrands > 0.0)
  {
    // The expected count is linear in maxDensity: scale it, rounding down so the cap holds.
    const double scale = maxStrands / mapStrands;
    cappedDensity = static_cast<float>(static_cast<double>(style.growth.maxDensity) * scale);
    cappedDensity = std::nextafter(cappedDensity, 0.0f);
    result.capped = true;
    result.estimate.expectedStrands = maxStrands + single;
    const auto nodes = static_cast<std::uint64_t>(result.estimate.nodesPerStrand);
    result.estimate.groomBytes = bytesFor(
      result.estimate.expectedStrands, groomBytesPerStrand(result.estimate.nodesPerStrand));
    result.estimate.polylineBytes = bytesFor(result.estimate.expectedStrands, 40u * nodes + 16u);
    result.estimate.renderBytes = bytesFor(result.estimate.expectedStrands, 40u * nodes);
    char density[64];
    std::snprintf(density,
      sizeof(density),
      "%g to %g",
      static_cast<double>(style.growth.maxDensity),
      static_cast<double>(cappedDensity));
    result.warning = styleName + ": the maps ask for about " + count(mapStrands) +
      " strands, more than the cap of " + count(maxStrands) + " per style; growth.max_density " +
      "is scaled from " + density + " for this growth";
  }

  const std::uint64_t needed = result.estimate.totalBytes(polylines, render);
  const std::uint64_t physical = physicalMemoryBytes();
  std::uint64_t limit = memoryLimit;
  std::string why = "the growth memory limit";
  if (physical > 0 && physical < limit)
  {
    limit = physical;
    why = "this machine's memory";
  }
  if (needed > limit)
  {
    throw Error(styleName + ": growing about " + count(result.estimate.expectedStrands) +
      " strands of " + std::to_string(result.estimate.nodesPerStrand) + " nodes needs about " +
      gibibytes(needed) + (polylines || render ? " (strands, polylines" : " (strands") +
      (render ? ", render buffers)" : ")") + "; " + why + " is " + gibibytes(limit) +
      ": lower growth.max_density or growth.segments, or paint less density");
  }
  style.growth.maxDensity = cappedDensity;
  return result;
}
} // namespace hair
