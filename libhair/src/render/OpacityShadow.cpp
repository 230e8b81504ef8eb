#include "hair/render/OpacityShadow.h"

#include "hair/core/Error.h"
#include "hair/core/Parallel.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hair
{
OpacityShadow::OpacityShadow(std::span<const glm::vec3> points,
  std::span<const std::size_t> offsets,
  std::span<const float> widths,
  float width,
  const glm::vec3& towardsLight,
  const OpacityShadowOptions& options)
{
  if (!widths.empty() && widths.size() != points.size())
  {
    throw Error("opacity shadow: " + std::to_string(points.size()) + " points but " +
      std::to_string(widths.size()) + " widths");
  }
  if (!offsets.empty() &&
    (offsets.back() > points.size() || !std::is_sorted(offsets.begin(), offsets.end())))
  {
    throw Error("opacity shadow: line offsets out of order or past the " +
      std::to_string(points.size()) + " points");
  }
  const float lightLength = glm::length(towardsLight);
  if (!(lightLength > 0.0f) || !std::isfinite(lightLength))
  {
    throw Error("opacity shadow: the light's direction is zero or not finite");
  }
  if (options.columns < 1 || options.slices < 1 || !(options.opacity >= 0.0f))
  {
    throw Error("opacity shadow: columns and slices must be positive, opacity not negative");
  }
  // (u, v) across the light, w towards it.
  w_ = towardsLight / lightLength;
  const glm::vec3 a =
    std::abs(w_.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  u_ = glm::normalize(glm::cross(a, w_));
  v_ = glm::cross(w_, u_);
  glm::vec3 lo(std::numeric_limits<float>::max());
  glm::vec3 hi(std::numeric_limits<float>::lowest());
  for (const glm::vec3& p : points)
  {
    const glm::vec3 q(glm::dot(p, u_), glm::dot(p, v_), glm::dot(p, w_));
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
  if (points.empty() || !(hi.x >= lo.x))
  {
    return; // nothing casts a shadow: depth 0 everywhere
  }
  const float across = std::max({ hi.x - lo.x, hi.y - lo.y, 1e-6f });
  cell_ = across / static_cast<float>(options.columns);
  slice_ = std::max(hi.z - lo.z, 1e-6f) / static_cast<float>(options.slices);
  // One cell of margin on every side, so that every point's trilinear footprint is inside.
  lo_ = glm::vec3(lo.x - cell_, lo.y - cell_, 0.0f);
  wTop_ = hi.z + slice_;
  nu_ = static_cast<int>(std::ceil((hi.x - lo.x) / cell_)) + 3;
  nv_ = static_cast<int>(std::ceil((hi.y - lo.y) / cell_)) + 3;
  ns_ = options.slices + 3;
  const auto at = [&](int i, int j, int k)
  {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(nv_) +
             static_cast<std::size_t>(j)) *
      static_cast<std::size_t>(nu_) +
      static_cast<std::size_t>(i);
  };
  // The deposits, trilinearly onto grid points, in segment order (one thread: the sums are the
  // same bits every time).
  std::vector<float> deposit(
    static_cast<std::size_t>(nu_) * static_cast<std::size_t>(nv_) * static_cast<std::size_t>(ns_),
    0.0f);
  const float inverseCell = 1.0f / cell_;
  const float inverseSlice = 1.0f / slice_;
  const auto splat = [&](const glm::vec3& x, float area)
  {
    const float gu = (glm::dot(x, u_) - lo_.x) * inverseCell;
    const float gv = (glm::dot(x, v_) - lo_.y) * inverseCell;
    const float gs = (wTop_ - glm::dot(x, w_)) * inverseSlice;
    const int i = std::clamp(static_cast<int>(gu), 0, nu_ - 2);
    const int j = std::clamp(static_cast<int>(gv), 0, nv_ - 2);
    const int k = std::clamp(static_cast<int>(gs), 0, ns_ - 2);
    const float fu = std::clamp(gu - static_cast<float>(i), 0.0f, 1.0f);
    const float fv = std::clamp(gv - static_cast<float>(j), 0.0f, 1.0f);
    const float fs = std::clamp(gs - static_cast<float>(k), 0.0f, 1.0f);
    for (int dk = 0; dk < 2; ++dk)
    {
      const float ws = area * (dk == 0 ? 1.0f - fs : fs);
      for (int dj = 0; dj < 2; ++dj)
      {
        const float wv = ws * (dj == 0 ? 1.0f - fv : fv);
        float* row = deposit.data() + at(i, j + dj, k + dk);
        row[0] += wv * (1.0f - fu);
        row[1] += wv * fu;
      }
    }
  };
  for (std::size_t line = 0; line + 1 < offsets.size(); ++line)
  {
    for (std::size_t p = offsets[line]; p + 1 < offsets[line + 1]; ++p)
    {
      const glm::vec3 start = points[p];
      const glm::vec3 d = points[p + 1] - start;
      const float w = widths.empty() ? width : 0.5f * (widths[p] + widths[p + 1]);
      const float area = glm::length(d) * w;
      if (!(area > 0.0f))
      {
        continue;
      }
      // A sample at least every half cell along the segment, each at the middle of its piece.
      const float span = std::max({ std::abs(glm::dot(d, u_)) * inverseCell,
        std::abs(glm::dot(d, v_)) * inverseCell,
        std::abs(glm::dot(d, w_)) * inverseSlice });
      const int samples = std::clamp(static_cast<int>(std::ceil(2.0f * span)), 1, 4096);
      const float share = 1.0f / static_cast<float>(samples);
      for (int s = 0; s < samples; ++s)
      {
        splat(start + ((static_cast<float>(s) + 0.5f) * share) * d, area * share);
      }
    }
  }
  // τ at slice k: the deposits of the slices nearer the light, and half of its own (a point on a
  // grid point is in the middle of what it deposited there), per unit of a column's section.
  depth_.assign(deposit.size(), 0.0f);
  const float perArea = options.opacity / (cell_ * cell_);
  const std::size_t plane = static_cast<std::size_t>(nu_) * static_cast<std::size_t>(nv_);
  std::vector<float> running(plane, 0.0f);
  for (int k = 0; k < ns_; ++k)
  {
    const float* in = deposit.data() + static_cast<std::size_t>(k) * plane;
    float* out = depth_.data() + static_cast<std::size_t>(k) * plane;
    for (std::size_t c = 0; c < plane; ++c)
    {
      out[c] = (running[c] + 0.5f * in[c]) * perArea;
      running[c] += in[c];
    }
  }
}

float OpacityShadow::depth(const glm::vec3& x) const
{
  if (depth_.empty())
  {
    return 0.0f;
  }
  const float gu = (glm::dot(x, u_) - lo_.x) / cell_;
  const float gv = (glm::dot(x, v_) - lo_.y) / cell_;
  const float gs = (wTop_ - glm::dot(x, w_)) / slice_;
  if (!(gu >= 0.0f && gv >= 0.0f && gu <= static_cast<float>(nu_ - 1) &&
        gv <= static_cast<float>(nv_ - 1)) ||
    !(gs >= 0.0f))
  {
    return 0.0f; // beside the hair, or on its lit side: nothing in front
  }
  const int i = std::min(static_cast<int>(gu), nu_ - 2);
  const int j = std::min(static_cast<int>(gv), nv_ - 2);
  // Beyond the last slice the depth stays that of the last one (nothing more in front).
  const float s = std::min(gs, static_cast<float>(ns_ - 1));
  const int k = std::min(static_cast<int>(s), ns_ - 2);
  const float fu = gu - static_cast<float>(i);
  const float fv = gv - static_cast<float>(j);
  const float fs = s - static_cast<float>(k);
  const std::size_t plane = static_cast<std::size_t>(nu_) * static_cast<std::size_t>(nv_);
  const float* base = depth_.data() + static_cast<std::size_t>(k) * plane +
    static_cast<std::size_t>(j) * static_cast<std::size_t>(nu_) + static_cast<std::size_t>(i);
  const auto bilinear = [&](const float* q)
  {
    const float lower = q[0] + fu * (q[1] - q[0]);
    const float upper = q[nu_] + fu * (q[nu_ + 1] - q[nu_]);
    return lower + fv * (upper - lower);
  };
  const float near = bilinear(base);
  const float far = bilinear(base + plane);
  return near + fs * (far - near);
}

float OpacityShadow::transmittance(const glm::vec3& p) const
{
  return std::exp(-depth(p));
}

void OpacityShadow::transmittances(std::span<const glm::vec3> points,
  std::span<float> out,
  int threads) const
{
  if (out.size() != points.size())
  {
    throw Error("opacity shadow: " + std::to_string(points.size()) + " points but room for " +
      std::to_string(out.size()) + " transmittances");
  }
  constexpr std::size_t kChunk = 16384;
  parallelFor((points.size() + kChunk - 1) / kChunk,
    threads,
    [&](std::size_t chunk)
    {
      const std::size_t end = std::min(points.size(), (chunk + 1) * kChunk);
      for (std::size_t p = chunk * kChunk; p < end; ++p)
      {
        out[p] = transmittance(points[p]);
      }
    });
}

} // namespace hair
