#pragma once
/**
 * @file OpacityShadow.h
 * @brief Hair's shadow on itself (and on what it covers) from a directional light: an opacity
 * shadow volume, Kim & Neumann 2001's opacity shadow maps as one grid of slices aligned with the
 * light.
 *
 * Each segment of fibre deposits the area it shows the light (its length times the fibre's width)
 * into the grid, trilinearly, spread along itself. Summed slice
 * by slice from the light and divided by a column's cross section, the deposits give the optical
 * depth τ in front of every grid point: the fibres' projected area per unit area, which for fibres
 * placed at random lets through exp(−τ) of the light (Beer–Lambert). A point's transmittance is
 * exp(−τ) at the point (trilinear in τ): 1 on the lit side of everything.
 */
#include <glm/vec3.hpp>

#include <cstddef>
#include <span>
#include <vector>

namespace hair
{
struct OpacityShadowOptions
{
  int columns =
    160;            ///< grid cells across the larger side of the points' extent seen from the light
  int slices = 128; ///< grid cells along the light
  /// The share of a fibre's projected area that stops light (1: opaque fibres).
  float opacity = 1.0f;
};

/**
 * @class OpacityShadow
 * @brief The optical depth of a set of fibre pieces seen from one directional light.
 */
class OpacityShadow
{
public:
  /**
   * The fibres: polylines of @p points; @p offsets: (#lines + 1) the first point of each line,
   * then the total; @p widths: one per point (object units), or empty for @p width everywhere.
   * Each segment deposits its projected area (length × mean width) along itself, a sample at
   * least every half cell. @p towardsLight: towards the light, not necessarily unit. Throws
   * hair::Error when the sizes disagree, the direction is zero or the options are not positive.
   */
  OpacityShadow(std::span<const glm::vec3> points,
    std::span<const std::size_t> offsets,
    std::span<const float> widths,
    float width,
    const glm::vec3& towardsLight,
    const OpacityShadowOptions& options = {});

  /// The optical depth in front of @p p (0 on the lit side of every point, and outside the grid).
  float depth(const glm::vec3& p) const;
  /// exp(−depth(p)).
  float transmittance(const glm::vec3& p) const;
  /// transmittance() of every point of @p points into @p out (same size), in parallel (@p threads
  /// 0: all cores); each point's value does not depend on the thread count.
  void transmittances(std::span<const glm::vec3> points,
    std::span<float> out,
    int threads = 0) const;

  /// Grid points across (u, v) and along the light.
  int columnsU() const { return nu_; }
  int columnsV() const { return nv_; }
  int slices() const { return ns_; }
  std::size_t memoryBytes() const { return depth_.size() * sizeof(float); }

private:
  glm::vec3 u_{ 1.0f, 0.0f, 0.0f }, v_{ 0.0f, 1.0f, 0.0f }, w_{ 0.0f, 0.0f, 1.0f };
  glm::vec3 lo_{ 0.0f }; ///< the grid's origin in (u, v, w) coordinates; slices run from w's top
  float wTop_ = 0.0f;
  float cell_ = 1.0f;  ///< across the light
  float slice_ = 1.0f; ///< along it
  int nu_ = 0, nv_ = 0, ns_ = 0;
  std::vector<float> depth_; ///< (ns_ × nv_ × nu_), u fastest: optical depth at each grid point
};

} // namespace hair
