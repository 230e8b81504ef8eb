#pragma once
/**
 * @file HelixMeasure.h
 * @brief A curled strand's radius and pitch, measured from its nodes alone (statistics' curl
 * radius and pitch; not the curl map's request).
 *
 * For nodes of a circular helix at equal steps, the second differences D_k = x_{k+2} − 2 x_{k+1}
 * + x_k point at the axis, turn by the helix's angle Δ per node about it, and have length
 * 2 r (1 − cos Δ) exactly; the rise per node is the first difference along D_k × D_{k+1}. Each
 * pair of consecutive second differences gives one estimate; a window counts as helical when it
 * turns by 10° to 170° (a planar bend turns by about 0° or 180°, a straight strand has none).
 */
#include <glm/vec3.hpp>

#include <optional>
#include <span>

namespace hair
{
struct HelixMeasure
{
  float radius = 0.0f; ///< object units
  float pitch = 0.0f;  ///< rise per turn along the axis, object units
};

/**
 * The median radius and pitch over the helical windows of the polyline @p nodes (root first), or
 * none when fewer than half its windows, or fewer than two, are helical.
 */
std::optional<HelixMeasure> measureHelix(std::span<const glm::vec3> nodes);
} // namespace hair
