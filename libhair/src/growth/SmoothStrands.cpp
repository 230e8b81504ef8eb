#include "hair/growth/SmoothStrands.h"

#include "hair/core/Error.h"

#include <string>

namespace hair
{
void sampleCatmullRom(std::span<const glm::vec3> nodes,
  int samplesPerSegment,
  std::span<glm::vec3> out)
{
  const std::size_t n = nodes.size();
  const auto s = static_cast<std::size_t>(samplesPerSegment);
  if (n == 0)
  {
    return;
  }
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    const glm::vec3& p1 = nodes[i];
    const glm::vec3& p2 = nodes[i + 1];
    const glm::vec3 p0 = i > 0 ? nodes[i - 1] : 2.0f * p1 - p2;
    const glm::vec3 p3 = i + 2 < n ? nodes[i + 2] : 2.0f * p2 - p1;
    // C(t) = P1 + t (a + t (b + t c)), the uniform Catmull-Rom basis.
    const glm::vec3 a = 0.5f * (p2 - p0);
    const glm::vec3 b = 0.5f * (2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3);
    const glm::vec3 c = 0.5f * (3.0f * (p1 - p2) + p3 - p0);
    out[i * s] = p1;
    for (std::size_t k = 1; k < s; ++k)
    {
      const float t = static_cast<float>(k) / static_cast<float>(s);
      out[i * s + k] = p1 + t * (a + t * (b + t * c));
    }
  }
  out[(n - 1) * s] = nodes[n - 1];
}

Groom smoothGroom(const Groom& groom, int samplesPerSegment)
{
  if (samplesPerSegment < 1 || samplesPerSegment > kMaxCurveSamples)
  {
    throw Error("curve samples: " + std::to_string(samplesPerSegment) +
      " points a segment; expected 1 to " + std::to_string(kMaxCurveSamples));
  }
  const int nodes = groom.nodesPerStrand();
  const int smoothNodes = (nodes - 1) * samplesPerSegment + 1;
  Groom out(smoothNodes, groom.tilesX(), groom.tilesY(), groom.tileSize());
  const auto from = static_cast<std::size_t>(nodes);
  const auto to = static_cast<std::size_t>(smoothNodes);
  for (std::size_t t = 0; t < groom.tileCount(); ++t)
  {
    const StrandTile& in = groom.tile(t);
    StrandTile& tile = out.tile(t);
    tile = in;
    tile.nodes.resize(in.strandCount() * to);
    for (std::size_t strand = 0; strand < in.strandCount(); ++strand)
    {
      sampleCatmullRom(std::span<const glm::vec3>(in.nodes).subspan(strand * from, from),
        samplesPerSegment,
        std::span<glm::vec3>(tile.nodes).subspan(strand * to, to));
    }
  }
  return out;
}
} // namespace hair
