#include "hair/brush/SurfaceBrush.h"

#include "hair/core/Error.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace hair
{
namespace
{
/// Closest point of triangle (a, b, c) to p in 2D, as barycentric weights (Ericson, 5.1.5).
glm::vec3 closestBarycentric(const glm::vec2& p,
  const glm::vec2& a,
  const glm::vec2& b,
  const glm::vec2& c)
{
  const glm::vec2 ab = b - a;
  const glm::vec2 ac = c - a;
  const glm::vec2 ap = p - a;
  const float d1 = glm::dot(ab, ap);
  const float d2 = glm::dot(ac, ap);
  if (d1 <= 0.0f && d2 <= 0.0f)
  {
    return { 1.0f, 0.0f, 0.0f };
  }
  const glm::vec2 bp = p - b;
  const float d3 = glm::dot(ab, bp);
  const float d4 = glm::dot(ac, bp);
  if (d3 >= 0.0f && d4 <= d3)
  {
    return { 0.0f, 1.0f, 0.0f };
  }
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f)
  {
    const float v = d1 / (d1 - d3);
    return { 1.0f - v, v, 0.0f };
  }
  const glm::vec2 cp = p - c;
  const float d5 = glm::dot(ab, cp);
  const float d6 = glm::dot(ac, cp);
  if (d6 >= 0.0f && d5 <= d6)
  {
    return { 0.0f, 0.0f, 1.0f };
  }
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f)
  {
    const float w = d2 / (d2 - d6);
    return { 1.0f - w, 0.0f, w };
  }
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f)
  {
    const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return { 0.0f, 1.0f - w, w };
  }
  const float denominator = 1.0f / (va + vb + vc);
  const float v = vb * denominator;
  const float w = vc * denominator;
  return { 1.0f - v - w, v, w };
}
} // namespace

float brushFalloff(float t, float falloff)
{
  if (!(t < 1.0f))
  {
    return 0.0f;
  }
  const float soft = std::clamp(falloff, 0.0f, 1.0f);
  const float core = 1.0f - soft;
  if (t <= core)
  {
    return 1.0f;
  }
  const float s = (t - core) / soft; // 0 at the core's edge, 1 at the rim
  return 1.0f - s * s * (3.0f - 2.0f * s);
}

SurfaceBrush::SurfaceBrush(const TriangleMesh& mesh,
  std::vector<FaceTexCoords> faceUVs,
  bool wrapsU)
  : mesh_(mesh)
  , faceUVs_(std::move(faceUVs))
  , wrapsU_(wrapsU)
{
  if (faceUVs_.size() != mesh_.faces.size())
  {
    throw Error("brush: " + std::to_string(faceUVs_.size()) + " texture triangles for " +
      std::to_string(mesh_.faces.size()) + " faces");
  }
  grid_ = FaceGrid(mesh_);
}

SurfaceBrush::SurfaceBrush(const HairGrower& grower)
  : SurfaceBrush(grower.displayMesh(),
      computeFaceTexCoords(grower.displayMesh(), grower.mapping()),
      grower.mapping().wrapsU())
{
}

std::vector<std::uint32_t> SurfaceBrush::facesNear(const glm::vec3& centre, float radius) const
{
  if (mesh_.faces.empty() || !(radius > 0.0f) || !std::isfinite(radius))
  {
    return {};
  }
  return grid_.facesInBox(centre - glm::vec3(radius), centre + glm::vec3(radius));
}

BrushFootprint SurfaceBrush::footprint(int width,
  int height,
  const glm::vec3& centre,
  float radius,
  float falloff) const
{
  BrushFootprint out;
  if (width <= 0 || height <= 0)
  {
    return out;
  }
  const std::vector<std::uint32_t> faces = facesNear(centre, radius);
  const glm::vec2 scale(static_cast<float>(width), static_cast<float>(height));
  constexpr float kReach = 0.75f; // texels: how far outside its triangle a texel still counts
  std::vector<TexelWeight> found;
  for (std::uint32_t fi : faces)
  {
    const auto& f = mesh_.faces[fi];
    const glm::vec3 p[3] = { mesh_.positions[f[0]], mesh_.positions[f[1]], mesh_.positions[f[2]] };
    const glm::vec2 t[3] = {
      faceUVs_[fi].uv[0] * scale, faceUVs_[fi].uv[1] * scale, faceUVs_[fi].uv[2] * scale
    };
    if (!std::isfinite(t[0].x + t[0].y + t[1].x + t[1].y + t[2].x + t[2].y))
    {
      continue;
    }
    const glm::vec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]);
    const float crossLength = glm::length(cross);
    const glm::vec3 faceNormal = crossLength > 0.0f ? cross / crossLength : glm::vec3(0.0f);
    const glm::vec2 lo = glm::min(t[0], glm::min(t[1], t[2])) - kReach;
    const glm::vec2 hi = glm::max(t[0], glm::max(t[1], t[2])) + kReach;
    const int y0 = std::max(0, static_cast<int>(std::floor(lo.y - 0.5f)));
    const int y1 = std::min(height - 1, static_cast<int>(std::ceil(hi.y - 0.5f)));
    int x0 = static_cast<int>(std::floor(lo.x - 0.5f));
    int x1 = static_cast<int>(std::ceil(hi.x - 0.5f));
    if (!wrapsU_)
    {
      x0 = std::max(0, x0);
      x1 = std::min(width - 1, x1);
    }
    // A face whose texels would cover most of the map is a mapping singularity, not a brush.
    if (x1 - x0 > width || static_cast<long>(x1 - x0) * (y1 - y0) > 1L << 20)
    {
      continue;
    }
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        const glm::vec2 q(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
        const glm::vec3 w = closestBarycentric(q, t[0], t[1], t[2]);
        const glm::vec2 nearest = w.x * t[0] + w.y * t[1] + w.z * t[2];
        if (glm::length(nearest - q) > kReach)
        {
          continue;
        }
        const glm::vec3 onSurface = w.x * p[0] + w.y * p[1] + w.z * p[2];
        const float distance = glm::length(onSurface - centre);
        const float weight = brushFalloff(distance / radius, falloff);
        if (!(weight > 0.0f))
        {
          continue;
        }
        const int wrapped = ((x % width) + width) % width;
        found.push_back({ static_cast<std::uint32_t>(y * width + wrapped), weight, faceNormal });
      }
    }
  }
  std::sort(found.begin(),
    found.end(),
    [](const TexelWeight& a, const TexelWeight& b)
    { return a.texel < b.texel || (a.texel == b.texel && a.weight > b.weight); });
  for (const TexelWeight& tw : found)
  {
    if (out.texels.empty() || out.texels.back().texel != tw.texel)
    {
      out.texels.push_back(tw); // the first of equal texels has the largest weight
    }
  }
  std::vector<std::uint32_t> indices;
  indices.reserve(out.texels.size());
  for (const TexelWeight& tw : out.texels)
  {
    indices.push_back(tw.texel);
  }
  out.rects = rectsOfTexels(indices, width);
  return out;
}

std::vector<TexelRect> rectsOfTexels(const std::vector<std::uint32_t>& texels, int width)
{
  std::vector<TexelRect> rects;
  if (texels.empty() || width <= 0)
  {
    return rects;
  }
  // Left and right halves apart: a footprint across the u seam of a wrapping map gives two
  // small rects, not one spanning the map.
  const int half = (width + 1) / 2;
  TexelRect side[2];
  bool used[2] = { false, false };
  for (std::uint32_t texel : texels)
  {
    const int x = static_cast<int>(texel % static_cast<std::uint32_t>(width));
    const int y = static_cast<int>(texel / static_cast<std::uint32_t>(width));
    const int s = x < half ? 0 : 1;
    if (!used[s])
    {
      side[s] = { x, y, x + 1, y + 1 };
      used[s] = true;
    }
    else
    {
      side[s].x0 = std::min(side[s].x0, x);
      side[s].y0 = std::min(side[s].y0, y);
      side[s].x1 = std::max(side[s].x1, x + 1);
      side[s].y1 = std::max(side[s].y1, y + 1);
    }
  }
  // Adjacent halves that meet in the middle are one rect.
  if (used[0] && used[1] && side[0].x1 == half && side[1].x0 == half)
  {
    rects.push_back({ side[0].x0,
      std::min(side[0].y0, side[1].y0),
      side[1].x1,
      std::max(side[0].y1, side[1].y1) });
    return rects;
  }
  for (int s = 0; s < 2; ++s)
  {
    if (used[s])
    {
      rects.push_back(side[s]);
    }
  }
  return rects;
}
} // namespace hair
