#include "StyleParameters.h"

namespace follicle
{
namespace
{
/// Exact comparison, field by field (floats compared bitwise-equal as values: what regrowth
/// depends on).
struct Differences
{
  std::vector<std::string> growth;
  std::vector<std::string> grower;
  std::vector<std::string> appearance;

  template<typename T>
  void check(std::vector<std::string>& list, const char* name, const T& a, const T& b)
  {
    if (!(a == b))
    {
      list.emplace_back(name);
    }
  }
};

Differences differences(const StyleParameters& a, const StyleParameters& b)
{
  Differences d;
  const hair::GrowthParameters& g = a.growth;
  const hair::GrowthParameters& h = b.growth;
  d.check(d.growth, "growth.seed", g.seed, h.seed);
  d.check(d.growth, "growth.density_mode", g.densityMode, h.densityMode);
  d.check(d.growth, "growth.bend_model", g.bendModel, h.bendModel);
  d.check(d.growth, "growth.max_density", g.maxDensity, h.maxDensity);
  d.check(d.growth, "growth.max_length", g.maxLength, h.maxLength);
  d.check(d.growth, "growth.max_growth_rate", g.maxGrowthRate, h.maxGrowthRate);
  d.check(d.growth, "growth.time", g.time, h.time);
  d.check(d.growth, "growth.segments", g.segments, h.segments);
  d.check(d.growth, "growth.stiffness", g.stiffness, h.stiffness);
  d.check(d.growth, "growth.gravity", g.gravity, h.gravity);
  d.check(d.growth, "growth.gravity_direction", g.gravityDirection, h.gravityDirection);
  d.check(d.growth, "growth.direction_jitter", g.directionJitter, h.directionJitter);
  d.check(d.growth, "growth.length_jitter", g.lengthJitter, h.lengthJitter);
  d.check(d.growth, "growth.colour_jitter", g.colourJitter, h.colourJitter);
  d.check(d.growth, "growth.comb_scale", g.combScale, h.combScale);
  d.check(d.growth, "growth.max_stiffness", g.maxStiffness, h.maxStiffness);
  d.check(d.growth, "growth.ageing_time", g.ageingTime, h.ageingTime);
  d.check(d.growth, "growth.max_width", g.maxWidth, h.maxWidth);
  d.check(d.growth, "growth.max_curl_radius", g.maxCurlRadius, h.maxCurlRadius);
  d.check(d.growth, "growth.max_curl_frequency", g.maxCurlFrequency, h.maxCurlFrequency);
  d.check(d.growth, "growth.max_frizz", g.maxFrizz, h.maxFrizz);
  d.check(d.growth, "growth.max_clump_radius", g.maxClumpRadius, h.maxClumpRadius);

  const hair::MappingParameters& m = a.mapping;
  const hair::MappingParameters& n = b.mapping;
  d.check(d.grower, "mapping.kind", m.kind, n.kind);
  d.check(d.grower, "mapping.fit_to_surface", m.fitToSurface, n.fitToSurface);
  d.check(d.grower, "mapping.centre", m.centre, n.centre);
  d.check(d.grower, "mapping.axis", m.axis, n.axis);
  d.check(d.grower, "mapping.front", m.front, n.front);
  d.check(d.grower, "mapping.height_range", m.heightMin, n.heightMin);
  if (m.heightMin == n.heightMin)
  {
    d.check(d.grower, "mapping.height_range", m.heightMax, n.heightMax);
  }
  d.check(d.grower, "mapping.atlas", m.atlas, n.atlas);

  const hair::VolumeParameters& v = a.volume;
  const hair::VolumeParameters& w = b.volume;
  d.check(d.grower, "bounding_volume.kind", v.kind, w.kind);
  d.check(d.grower, "bounding_volume.fit_scale", v.fitScale, w.fitScale);
  d.check(d.grower, "bounding_volume.centre", v.volume.centre, w.volume.centre);
  d.check(d.grower, "bounding_volume.radii", v.volume.radii, w.volume.radii);
  d.check(d.grower, "bounding_volume.axes", v.volume.axes, w.volume.axes);

  const hair::SurfaceCollisionParameters& c = a.collision;
  const hair::SurfaceCollisionParameters& e = b.collision;
  d.check(d.grower, "surface_collision.enabled", c.enabled, e.enabled);
  d.check(d.grower, "surface_collision.offset", c.offset, e.offset);
  d.check(d.grower, "surface_collision.min_root_angle", c.minRootAngle, e.minRootAngle);

  const hair::AppearanceParameters& p = a.appearance;
  const hair::AppearanceParameters& q = b.appearance;
  d.check(d.appearance, "appearance.shading", p.shading, q.shading);
  d.check(d.appearance, "appearance.root_to_tip", p.rootToTip, q.rootToTip);
  d.check(d.appearance, "appearance.colour_source", p.colourSource, q.colourSource);
  d.check(d.appearance, "appearance.eumelanin", p.eumelanin, q.eumelanin);
  d.check(d.appearance, "appearance.pheomelanin", p.pheomelanin, q.pheomelanin);
  d.check(d.appearance,
    "appearance.longitudinal_roughness",
    p.longitudinalRoughness,
    q.longitudinalRoughness);
  d.check(
    d.appearance, "appearance.azimuthal_roughness", p.azimuthalRoughness, q.azimuthalRoughness);
  d.check(d.appearance, "appearance.cuticle_tilt", p.cuticleTilt, q.cuticleTilt);
  d.check(d.appearance, "appearance.refractive_index", p.refractiveIndex, q.refractiveIndex);
  d.check(d.appearance, "appearance.shadows", p.shadows, q.shadows);

  const hair::ExportParameters& x = a.exports;
  const hair::ExportParameters& y = b.exports;
  d.check(d.appearance, "export.units", x.units, y.units);
  d.check(d.appearance, "export.up", x.up, y.up);
  d.check(d.appearance, "export.width", x.width, y.width);
  d.check(d.appearance, "export.tip_share", x.tipShare, y.tipShare);
  return d;
}
} // namespace

StyleParameters parametersOf(const hair::Style& style)
{
  return {
    style.growth, style.mapping, style.volume, style.collision, style.appearance, style.exports
  };
}

void setParametersOf(hair::Style& style, const StyleParameters& parameters)
{
  style.growth = parameters.growth;
  style.mapping = parameters.mapping;
  style.volume = parameters.volume;
  style.collision = parameters.collision;
  style.appearance = parameters.appearance;
  style.exports = parameters.exports;
}

ParameterScope scopeOf(const StyleParameters& before, const StyleParameters& after)
{
  const Differences d = differences(before, after);
  if (!d.grower.empty())
  {
    return ParameterScope::Grower;
  }
  if (!d.growth.empty())
  {
    return ParameterScope::Growth;
  }
  return d.appearance.empty() ? ParameterScope::Unchanged : ParameterScope::Appearance;
}

std::vector<std::string> changedFields(const StyleParameters& before, const StyleParameters& after)
{
  Differences d = differences(before, after);
  std::vector<std::string> all = std::move(d.growth);
  all.insert(all.end(), d.grower.begin(), d.grower.end());
  all.insert(all.end(), d.appearance.begin(), d.appearance.end());
  return all;
}
} // namespace follicle
