#include "StylingSession.h"

#include "hair/core/Error.h"
#include "hair/surface/MeshPreparation.h"

#include "hair/iso/Isosurface.h"

#include "MeshFiles.h"
#include "VolumeFiles.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace follicle
{
SessionSurface SessionSurface::share() const
{
  SessionSurface copy;
  copy.parametric = parametric;
  copy.mesh = mesh;
  copy.description = description;
  copy.source = source;
  copy.atlas = atlas;
  copy.collision = collision;
  return copy;
}

std::unique_ptr<hair::HairGrower> makeGrower(const SessionSurface& surface,
  const hair::Style& style)
{
  return surface.parametric
    ? std::make_unique<hair::HairGrower>(
        *surface.parametric, style, surface.atlas, surface.collision)
    : std::make_unique<hair::HairGrower>(surface.mesh, style, surface.atlas, surface.collision);
}

std::unique_ptr<hair::HairGrower> makeGrower(SessionSurface& surface, const hair::Style& style)
{
  const hair::SurfaceCollisionParameters& c = style.collision;
  if (c.enabled && (!surface.collision || !surface.collision->serves(c.offset)))
  {
    hair::CollisionSurfaceOptions options;
    options.offset = c.offset;
    surface.collision = surface.parametric
      ? hair::CollisionSurface::fromSurface(*surface.parametric, options)
      : hair::CollisionSurface::fromMesh(surface.mesh, options);
  }
  auto grower = makeGrower(static_cast<const SessionSurface&>(surface), style);
  if (grower->atlas())
  {
    surface.atlas = grower->atlas();
  }
  return grower;
}

SessionSurface loadMeshSurface(const std::string& path)
{
  SessionSurface surface;
  surface.mesh = hair::prepareMesh(readMeshFile(path));
  surface.description = path;
  return surface;
}

SessionSurface loadVolumeSurface(const std::string& path, float iso)
{
  const hair::TriangleMesh surface = hair::extractIsosurface(readVolumeFile(path), iso);
  SessionSurface result;
  result.mesh = hair::prepareMesh(hair::toPolygonSoup(surface, path));
  result.description = path + " @ " + std::to_string(iso);
  return result;
}

SessionSurface parametricSurface(const std::string& name)
{
  SessionSurface surface;
  surface.parametric = hair::makeParametricSurface(name);
  surface.description = name;
  return surface;
}

StylingSession::StylingSession()
  : style_(std::make_unique<hair::Style>(hair::makeEmptyStyle(64)))
{
}

StylingSession::~StylingSession() = default;

void StylingSession::reset(SessionSurface surface, hair::Style style, int threads)
{
  threads_ = threads;
  auto newStyle = std::make_unique<hair::Style>(std::move(style));
  // Build first: a mapping the surface cannot take throws here and leaves the session as it was.
  auto grower = makeGrower(surface, *newStyle);
  hair::Groom groom = grower->grow(threads_);
  adopt(std::move(surface), std::move(newStyle), std::move(grower), std::move(groom));
}

void StylingSession::adopt(SessionSurface surface,
  std::unique_ptr<hair::Style> style,
  std::unique_ptr<hair::HairGrower> grower,
  hair::Groom groom)
{
  auto brush = std::make_unique<hair::SurfaceBrush>(*grower);
  if (grower->atlas())
  {
    style->atlas = grower->atlas(); // saved with the style: its maps are painted on it
  }
  surface_ = std::move(surface);
  style_ = std::move(style);
  grower_ = std::move(grower);
  brush_ = std::move(brush);
  groom_ = std::move(groom);
  recorder_ = hair::StrokeRecorder{};
  lastStampPosition_.reset();
  modified_ = false;
  ++changeCount_;
}

void StylingSession::setStyle(hair::Style style)
{
  auto newStyle = std::make_unique<hair::Style>(std::move(style));
  auto grower = makeGrower(surface_, *newStyle);
  hair::Groom groom = grower->grow(threads_);
  SessionSurface surface = std::move(surface_);
  adopt(std::move(surface), std::move(newStyle), std::move(grower), std::move(groom));
}

void StylingSession::rebuild()
{
  auto grower = makeGrower(surface_, *style_);
  auto brush = std::make_unique<hair::SurfaceBrush>(*grower);
  if (grower->atlas())
  {
    style_->atlas = grower->atlas();
  }
  groom_ = grower->grow(threads_);
  grower_ = std::move(grower);
  brush_ = std::move(brush);
  touch();
}

void StylingSession::regrowAll()
{
  grower_->regrowAll(groom_, threads_);
}

void StylingSession::touch()
{
  modified_ = true;
  ++changeCount_;
}

void StylingSession::beginStroke()
{
  strokeSettings_ = settings_;
  recorder_.begin(*style_, hair::paintedMap(strokeSettings_.kind));
  lastStampPosition_.reset();
  strokeDirection_ = glm::vec3(0.0f);
}

StampResult StylingSession::stamp(const SurfaceHit& hit, double seconds)
{
  StampResult result;
  if (!recorder_.active() || !grower_)
  {
    return result;
  }
  const hair::BrushSettings& s = strokeSettings_;
  glm::vec3 direction(0.0f);
  float speed = 0.0f;
  if (s.kind == hair::BrushKind::Comb)
  {
    if (!lastStampPosition_)
    {
      // The first event of a comb stroke has no motion yet: remember where it started.
      lastStampPosition_ = hit.position;
      lastStampTime_ = seconds;
      return result;
    }
    const glm::vec3 motion = hit.position - *lastStampPosition_;
    const glm::vec3 n = glm::length(hit.normal) > 0.0f ? glm::normalize(hit.normal) : glm::vec3(0);
    const glm::vec3 tangent = motion - glm::dot(motion, n) * n;
    // Events closer than a few milliseconds apart are one motion, not an infinite speed.
    const double dt = std::max(seconds - lastStampTime_, 0.004);
    speed = static_cast<float>(glm::length(motion) / dt);
    direction = glm::length(tangent) > 1e-9f ? glm::normalize(tangent) : glm::vec3(0.0f);
    lastStampPosition_ = hit.position;
    lastStampTime_ = seconds;
    if (direction == glm::vec3(0.0f))
    {
      return result;
    }
  }
  const hair::MapKind map = hair::paintedMap(s.kind);
  const hair::Image& image = hair::mapImage(*style_, map);
  const hair::BrushFootprint footprint =
    brush_->footprint(image.width(), image.height(), hit.position, s.radius, s.falloff);
  result.texels = footprint.texels.size();
  if (footprint.empty())
  {
    return result;
  }
  recorder_.touch(footprint);
  const std::vector<hair::TexelRect> rects =
    hair::applyStamp(*style_, s, footprint, direction, speed);
  if (rects.empty())
  {
    return result;
  }
  result.tiles = regrowForRects(map, rects);
  touch();
  return result;
}

SessionEdit StylingSession::endStroke()
{
  SessionEdit edit;
  if (!recorder_.active())
  {
    return edit;
  }
  hair::MapEdit map = recorder_.finish();
  lastStampPosition_.reset();
  if (!map.empty())
  {
    edit.label = std::string(hair::brushName(strokeSettings_.kind)) + " stroke";
    edit.map = std::move(map);
  }
  return edit;
}

std::vector<std::size_t> StylingSession::regrowForRects(hair::MapKind map,
  const std::vector<hair::TexelRect>& rects)
{
  std::vector<std::size_t> tiles = hair::tilesForMapRects(*grower_, *style_, map, rects);
  grower_->regrowTiles(groom_, tiles, threads_);
  return tiles;
}

SessionEdit StylingSession::addSingleStrand(const SurfaceHit& hit)
{
  SessionEdit edit;
  edit.label = "place strand";
  edit.strandsBefore = style_->singleStrands;
  hair::SingleStrand strand;
  strand.root = hit.position;
  strand.direction =
    glm::length(hit.normal) > 0.0f ? glm::normalize(hit.normal) : glm::vec3(0.0f, 0.0f, 1.0f);
  strand.length = std::max(1e-3f, settings_.length * style_->growth.maxLength);
  strand.colour = settings_.colour;
  edit.strandsAfter = style_->singleStrands;
  edit.strandsAfter->push_back(strand);
  apply(edit, false);
  return edit;
}

SessionEdit StylingSession::removeSingleStrand(std::size_t index)
{
  SessionEdit edit;
  if (index >= style_->singleStrands.size())
  {
    return edit;
  }
  edit.label = "delete strand";
  edit.strandsBefore = style_->singleStrands;
  edit.strandsAfter = style_->singleStrands;
  edit.strandsAfter->erase(edit.strandsAfter->begin() + static_cast<std::ptrdiff_t>(index));
  apply(edit, false);
  return edit;
}

std::optional<std::size_t> StylingSession::nearestSingleStrand(const glm::vec3& point,
  float maxDistance) const
{
  std::optional<std::size_t> best;
  float bestDistance = maxDistance;
  for (std::size_t i = 0; i < style_->singleStrands.size(); ++i)
  {
    const float d = glm::length(style_->singleStrands[i].root - point);
    if (d <= bestDistance)
    {
      bestDistance = d;
      best = i;
    }
  }
  return best;
}

std::vector<std::size_t> StylingSession::apply(const SessionEdit& edit, bool undo)
{
  std::vector<std::size_t> tiles;
  if (edit.map)
  {
    const std::vector<hair::TexelRect> rects = hair::applyEdit(*style_, *edit.map, undo);
    tiles = regrowForRects(edit.map->map, rects);
  }
  if (edit.strandsBefore && edit.strandsAfter)
  {
    style_->singleStrands = undo ? *edit.strandsBefore : *edit.strandsAfter;
    const std::size_t single = groom_.singleStrandTileIndex();
    grower_->regrowTiles(groom_, { single }, threads_);
    tiles.push_back(single);
  }
  touch();
  return tiles;
}

void StylingSession::setGrowthTime(float time)
{
  if (style_->growth.time == time)
  {
    return;
  }
  style_->growth.time = time;
  regrowAll();
  touch();
}
} // namespace follicle
