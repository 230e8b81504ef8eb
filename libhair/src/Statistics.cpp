#include "hair/Statistics.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

namespace hair
{
GroomStatistics computeStatistics(const Groom& groom, const HairGrower& grower, int bins)
{
  GroomStatistics s;
  s.strands = groom.strandCount();
  s.nodes = groom.nodeCount();
  s.singleStrands = groom.tile(groom.singleStrandTileIndex()).strandCount();
  s.penetratingNodes = grower.countPenetratingNodes(groom);
  s.expectedStrands = grower.expectedStrandCount();
  s.surfaceArea = surfaceArea(grower.displayMesh());
  s.memoryBytes = groom.memoryBytes();

  float lo = std::numeric_limits<float>::max();
  float hi = 0.0f;
  double sum = 0.0;
  for (const StrandTile& tile : groom.tiles())
  {
    for (const float l : tile.lengths)
    {
      lo = std::min(lo, l);
      hi = std::max(hi, l);
      sum += l;
    }
  }
  s.length.histogram.assign(static_cast<std::size_t>(std::max(1, bins)), 0);
  if (s.strands == 0)
  {
    return s;
  }
  s.length.min = lo;
  s.length.max = hi;
  s.length.mean = static_cast<float>(sum / static_cast<double>(s.strands));
  const float width = hi > lo ? (hi - lo) / static_cast<float>(s.length.histogram.size()) : 1.0f;
  for (const StrandTile& tile : groom.tiles())
  {
    for (const float l : tile.lengths)
    {
      const auto bin = std::min(s.length.histogram.size() - 1,
        static_cast<std::size_t>(std::max(0.0f, (l - lo) / width)));
      ++s.length.histogram[bin];
    }
  }
  return s;
}

namespace
{
std::string number(double v)
{
  if (!std::isfinite(v))
  {
    return "null";
  }
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, result.ptr);
}
} // namespace

std::string statisticsToJson(const GroomStatistics& s)
{
  const std::size_t mapStrands = s.strands - s.singleStrands;
  std::ostringstream out;
  out << "{\n"
      << "  \"strands\": " << s.strands << ",\n"
      << "  \"nodes\": " << s.nodes << ",\n"
      << "  \"single_strands\": " << s.singleStrands << ",\n"
      << "  \"penetrating_nodes\": " << s.penetratingNodes << ",\n"
      << "  \"length\": { \"min\": " << number(s.length.min) << ", \"mean\": "
      << number(s.length.mean) << ", \"max\": " << number(s.length.max) << ", \"histogram\": [";
  for (std::size_t i = 0; i < s.length.histogram.size(); ++i)
  {
    out << (i ? ", " : "") << s.length.histogram[i];
  }
  out << "] },\n"
      << "  \"expected_strands\": " << number(s.expectedStrands) << ",\n"
      << "  \"achieved_over_expected\": "
      << number(s.expectedStrands > 0 ? static_cast<double>(mapStrands) / s.expectedStrands : 0.0)
      << ",\n"
      << "  \"surface_area\": " << number(s.surfaceArea) << ",\n"
      << "  \"strands_per_area\": "
      << number(s.surfaceArea > 0 ? static_cast<double>(s.strands) / s.surfaceArea : 0.0) << ",\n"
      << "  \"memory_bytes\": " << s.memoryBytes << ",\n"
      << "  \"bytes_per_strand\": "
      << number(s.strands ? static_cast<double>(s.memoryBytes) / static_cast<double>(s.strands) : 0.0)
      << ",\n"
      << "  \"grow_ms\": " << number(s.growMilliseconds) << "\n"
      << "}\n";
  return out.str();
}
} // namespace hair
