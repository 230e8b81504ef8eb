#include "StylingSession.h"

#include "hair/core/Error.h"
#include "hair/io/StrandIO.h"
#include "hair/surface/FaceGrid.h"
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

SessionSurface parametricSurface(const std::string& name,
  const hair::ParametricParameters& parameters)
{
  SessionSurface surface;
  surface.parametric = hair::makeParametricSurface(name, parameters);
  surface.description = hair::describeParametricSurface(*surface.parametric);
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
  strokeMirror_.reset();
  animation_.reset();
  frameCollision_.clear();
  frameCollisionOrder_.clear();
  frame_ = kRestFrame;
  measureSurface();
  modified_ = false;
  ++changeCount_;
}

void StylingSession::setStyle(hair::Style style)
{
  auto newStyle = std::make_unique<hair::Style>(std::move(style));
  auto grower = makeGrower(surface_, *newStyle);
  // On a frame of an animation the groom grows once, on that frame's pose, after adopt().
  const bool posed = animation_ && frame_ != kRestFrame;
  hair::Groom groom = posed ? hair::Groom() : grower->grow(threads_);
  SessionSurface surface = std::move(surface_);
  std::shared_ptr<const Animation> animation = std::move(animation_);
  auto frameCollision = std::move(frameCollision_);
  auto frameCollisionOrder = std::move(frameCollisionOrder_);
  const int frame = frame_;
  adopt(std::move(surface), std::move(newStyle), std::move(grower), std::move(groom));
  animation_ = std::move(animation);
  frameCollision_ = std::move(frameCollision);
  frameCollisionOrder_ = std::move(frameCollisionOrder);
  frame_ = frame;
  if (posed)
  {
    poseGrower();
    groom_ = grower_->grow(threads_);
  }
}

void StylingSession::rebuild()
{
  auto grower = makeGrower(surface_, *style_);
  auto brush = std::make_unique<hair::SurfaceBrush>(*grower);
  if (grower->atlas())
  {
    style_->atlas = grower->atlas();
  }
  grower_ = std::move(grower);
  brush_ = std::move(brush); // on the rest pose: strokes paint the rest pose's maps
  measureSurface();
  poseGrower();
  groom_ = grower_->grow(threads_);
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

float StylingSession::defaultRootWidth() const
{
  return style_->exports.width > 0.0f ? style_->exports.width
                                      : hair::kDefaultWidthFraction * surfaceSize_;
}

namespace
{
/// A new thickness map gives every strand widths, a clump map every strand a clump key (0: none),
/// an ageing map may move a blended colour by a rounding: every tile regrows. Curl 0 and the
/// exact stiffness grow every strand bit for bit.
bool regrowsAllWhenCreated(hair::MapKind map)
{
  return map == hair::MapKind::Thickness || map == hair::MapKind::Clump ||
    map == hair::MapKind::Ageing;
}
} // namespace

StrokeStart StylingSession::beginStroke()
{
  StrokeStart start;
  strokeSettings_ = settings_;
  strokeCreated_.reset();
  strokeParametersBefore_.reset();
  strokeFill_ = hair::Image();
  const hair::MapKind map = hair::paintedMap(strokeSettings_.kind);
  if (grower_ && hair::isOptionalMap(map) && hair::mapImage(*style_, map).empty())
  {
    hair::NeutralMap fresh = hair::neutralMap(*style_, map, defaultRootWidth());
    start.message = fresh.message;
    if (fresh.image.empty())
    {
      start.painting = false;
      start.message = "No " + std::string(hair::mapName(map)) + " map: " + fresh.message;
      recorder_.begin(*style_, map); // an empty map: the stroke records and paints nothing
      strokeMirror_.reset();
      return start;
    }
    strokeParametersBefore_ = parametersOf(*style_);
    style_->growth = fresh.growth; // scales that only the new map reads: nothing regrows
    hair::mapImage(*style_, map) = fresh.image;
    strokeFill_ = std::move(fresh.image);
    strokeCreated_ = map;
    start.createdMap = true;
    start.message = "New " + std::string(hair::mapName(map)) + " map" +
      (start.message.empty() ? std::string() : "; " + start.message);
    if (regrowsAllWhenCreated(map))
    {
      regrowAll();
      start.regrewAll = true;
    }
    touch();
  }
  recorder_.begin(*style_, map);
  strokeMirror_ = mirrorPlane(mirror_);
  return start;
}

StampResult StylingSession::stamp(const StrokeStamp& stamp)
{
  return stamps({ stamp });
}

StampResult StylingSession::stamps(const std::vector<StrokeStamp>& stamps)
{
  StampResult result;
  if (!recorder_.active() || !grower_ || stamps.empty())
  {
    return result;
  }
  std::vector<hair::TexelRect> rects;
  for (const StrokeStamp& shown : stamps)
  {
    // Picked on the pose shown; painted on the rest pose, whose maps every frame grows from.
    const SurfaceHit hit = restHit(shown.hit);
    const glm::vec3 direction = restDirection(shown.hit.face, shown.direction);
    paint(hit, direction, shown.speed, rects, result);
    if (strokeMirror_)
    {
      if (const std::optional<SurfaceHit> image =
            mirrored(hit, *strokeMirror_, strokeSettings_.radius))
      {
        paint(*image, strokeMirror_->vector(direction), shown.speed, rects, result);
      }
    }
  }
  if (rects.empty())
  {
    return result;
  }
  result.tiles = regrowForRects(hair::paintedMap(strokeSettings_.kind), rects);
  touch();
  return result;
}

void StylingSession::paint(const SurfaceHit& hit,
  const glm::vec3& direction,
  float speed,
  std::vector<hair::TexelRect>& rects,
  StampResult& result)
{
  const hair::BrushSettings& s = strokeSettings_;
  glm::vec3 along(0.0f);
  if (s.kind == hair::BrushKind::Comb)
  {
    // The stroke's direction in the tangent plane: a stamp without one does not comb.
    const float normalLength = glm::length(hit.normal);
    const glm::vec3 n = normalLength > 0.0f ? hit.normal / normalLength : glm::vec3(0.0f);
    const glm::vec3 tangent = direction - glm::dot(direction, n) * n;
    const float length = glm::length(tangent);
    if (!(length > 1e-6f))
    {
      return;
    }
    along = tangent / length;
  }
  const hair::MapKind map = hair::paintedMap(s.kind);
  const hair::Image& image = hair::mapImage(*style_, map);
  if (image.empty())
  {
    return; // an optional map that could not be created
  }
  const hair::BrushFootprint footprint =
    brush_->footprint(image.width(), image.height(), hit.position, s.radius, s.falloff);
  ++result.stamps;
  result.texels += footprint.texels.size();
  if (footprint.empty())
  {
    return;
  }
  recorder_.touch(footprint);
  const std::vector<hair::TexelRect> changed =
    hair::applyStamp(*style_, s, footprint, along, speed);
  rects.insert(rects.end(), changed.begin(), changed.end());
}

SessionEdit StylingSession::endStroke()
{
  SessionEdit edit;
  if (!recorder_.active())
  {
    return edit;
  }
  hair::MapEdit map = recorder_.finish();
  strokeMirror_.reset();
  if (!map.empty())
  {
    edit.label = std::string(hair::brushName(strokeSettings_.kind)) + " stroke";
    edit.map = std::move(map);
  }
  if (strokeCreated_)
  {
    const StyleParameters after = parametersOf(*style_);
    if (edit.map)
    {
      edit.createdMap = strokeCreated_;
      edit.createdFill = std::move(strokeFill_);
      if (scopeOf(*strokeParametersBefore_, after) != ParameterScope::Unchanged)
      {
        edit.parametersBefore = strokeParametersBefore_;
        edit.parametersAfter = after;
      }
    }
    else
    {
      // Painted nothing: the style is as it was, the map and its scales gone again.
      removeCreatedMap(*strokeCreated_, *strokeParametersBefore_);
    }
    strokeCreated_.reset();
    strokeParametersBefore_.reset();
    strokeFill_ = hair::Image();
  }
  return edit;
}

void StylingSession::removeCreatedMap(hair::MapKind map, const StyleParameters& before)
{
  hair::mapImage(*style_, map) = hair::Image();
  setParametersOf(*style_, before);
  if (regrowsAllWhenCreated(map))
  {
    regrowAll();
  }
  touch();
}

glm::vec3 MirrorPlane::point(const glm::vec3& p) const
{
  return p - 2.0f * glm::dot(p - origin, normal) * normal;
}

glm::vec3 MirrorPlane::vector(const glm::vec3& v) const
{
  return v - 2.0f * glm::dot(v, normal) * normal;
}

std::optional<MirrorPlane> StylingSession::mirrorPlane(MirrorMode mode) const
{
  MirrorPlane plane;
  plane.origin = surfaceCentre_;
  switch (mode)
  {
    case MirrorMode::Off:
      return std::nullopt;
    case MirrorMode::X:
      plane.normal = { 1.0f, 0.0f, 0.0f };
      return plane;
    case MirrorMode::Y:
      plane.normal = { 0.0f, 1.0f, 0.0f };
      return plane;
    case MirrorMode::Z:
      plane.normal = { 0.0f, 0.0f, 1.0f };
      return plane;
    case MirrorMode::Mapping:
      break;
  }
  if (!grower_)
  {
    return std::nullopt;
  }
  // The plane holding the mapping's axis and front (left and right of a face that looks along
  // front), through the mapping's centre; for uv and parametric mappings, through the
  // surface's centre with the style's axis and front.
  const hair::ResolvedMapping& m = grower_->mapping();
  if (m.kind == hair::MappingKind::Cylindrical || m.kind == hair::MappingKind::Spherical)
  {
    plane.origin = m.centre;
    plane.normal = glm::normalize(m.side);
    return plane;
  }
  const hair::MappingParameters& p = style_->mapping;
  const glm::vec3 side = glm::cross(p.axis, p.front);
  if (!(glm::length(side) > 1e-6f))
  {
    return std::nullopt;
  }
  plane.normal = glm::normalize(side);
  return plane;
}

std::optional<SurfaceHit> StylingSession::mirrored(const SurfaceHit& hit,
  const MirrorPlane& plane,
  float reach) const
{
  if (!brush_)
  {
    return std::nullopt;
  }
  const glm::vec3 image = plane.point(hit.position);
  const hair::TriangleMesh& mesh = brush_->mesh();
  std::optional<SurfaceHit> best;
  float bestDistance = reach;
  for (const std::uint32_t f : brush_->facesNear(image, reach))
  {
    const auto& t = mesh.faces[f];
    const glm::vec3 q = hair::closestPointOnTriangle(
      image, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]);
    const float d = glm::length(q - image);
    if (d <= bestDistance)
    {
      bestDistance = d;
      best = SurfaceHit{ f, q, glm::normalize(plane.vector(hit.normal)) };
    }
  }
  return best;
}

void StylingSession::measureSurface()
{
  const hair::TriangleMesh& mesh = grower_->displayMesh();
  if (mesh.positions.empty())
  {
    surfaceSize_ = 1.0f;
    surfaceCentre_ = glm::vec3(0.0f);
    return;
  }
  glm::vec3 lo = mesh.positions.front();
  glm::vec3 hi = lo;
  for (const glm::vec3& p : mesh.positions)
  {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  surfaceSize_ = std::max(glm::length(hi - lo), 1e-6f);
  surfaceCentre_ = 0.5f * (lo + hi);
}

ParameterScope StylingSession::setParameters(const StyleParameters& parameters)
{
  const StyleParameters before = parametersOf(*style_);
  const ParameterScope scope = scopeOf(before, parameters);
  switch (scope)
  {
    case ParameterScope::Unchanged:
      return scope;
    case ParameterScope::Appearance:
      setParametersOf(*style_, parameters);
      break;
    case ParameterScope::Growth:
      setParametersOf(*style_, parameters);
      regrowAll();
      break;
    case ParameterScope::Grower:
      setParametersOf(*style_, parameters);
      try
      {
        rebuild();
      }
      catch (...)
      {
        // A mapping or volume the surface cannot take: rebuild() built nothing; the grower
        // and groom are those of the old parameters.
        setParametersOf(*style_, before);
        throw;
      }
      break;
  }
  touch();
  return scope;
}

SessionEdit StylingSession::editParameters(const StyleParameters& after, const std::string& label)
{
  SessionEdit edit;
  const StyleParameters before = parametersOf(*style_);
  if (scopeOf(before, after) == ParameterScope::Unchanged)
  {
    return edit;
  }
  setParameters(after);
  edit.label = label;
  edit.parametersBefore = before;
  edit.parametersAfter = after;
  return edit;
}

std::vector<std::size_t> StylingSession::regrowForRects(hair::MapKind map,
  const std::vector<hair::TexelRect>& rects)
{
  std::vector<std::size_t> tiles = hair::tilesForMapRects(*grower_, *style_, map, rects);
  grower_->regrowTiles(groom_, tiles, threads_);
  return tiles;
}

SessionEdit StylingSession::addSingleStrand(const SurfaceHit& shown)
{
  const SurfaceHit hit = restHit(shown);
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

std::optional<std::size_t> StylingSession::nearestSingleStrand(const SurfaceHit& shown,
  float maxDistance) const
{
  const glm::vec3 point = restHit(shown).position;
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

EditResult StylingSession::apply(const SessionEdit& edit, bool undo)
{
  EditResult result;
  if (edit.createdMap && edit.map)
  {
    // A stroke that created its map: all of it goes, or comes back, in one piece. Its texels
    // regrow; a map whose creation regrew everything regrows everything again.
    const hair::MapKind map = *edit.createdMap;
    std::vector<hair::TexelRect> rects;
    if (undo)
    {
      rects = hair::applyEdit(*style_, *edit.map, true);
      result.tiles = hair::tilesForMapRects(*grower_, *style_, edit.map->map, rects);
      removeCreatedMap(map, edit.parametersBefore ? *edit.parametersBefore : parametersOf(*style_));
    }
    else
    {
      if (edit.parametersAfter)
      {
        setParametersOf(*style_, *edit.parametersAfter);
      }
      hair::mapImage(*style_, map) = edit.createdFill;
      rects = hair::applyEdit(*style_, *edit.map, false);
      result.tiles = hair::tilesForMapRects(*grower_, *style_, edit.map->map, rects);
      touch();
    }
    if (regrowsAllWhenCreated(map))
    {
      if (!undo)
      {
        regrowAll();
      }
      result.tiles.clear();
      result.scope = ParameterScope::Growth;
    }
    else
    {
      grower_->regrowTiles(groom_, result.tiles, threads_);
    }
    return result;
  }
  if (edit.parametersBefore && edit.parametersAfter)
  {
    result.scope = setParameters(undo ? *edit.parametersBefore : *edit.parametersAfter);
  }
  if (edit.map)
  {
    const std::vector<hair::TexelRect> rects = hair::applyEdit(*style_, *edit.map, undo);
    result.tiles = regrowForRects(edit.map->map, rects);
  }
  if (edit.strandsBefore && edit.strandsAfter)
  {
    style_->singleStrands = undo ? *edit.strandsBefore : *edit.strandsAfter;
    const std::size_t single = groom_.singleStrandTileIndex();
    grower_->regrowTiles(groom_, { single }, threads_);
    result.tiles.push_back(single);
  }
  touch();
  return result;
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

void StylingSession::setAnimation(std::shared_ptr<const Animation> animation)
{
  frameCollision_.clear();
  frameCollisionOrder_.clear();
  animation_ = std::move(animation);
  if (animation_)
  {
    frameCollision_.resize(animation_->frameCount());
  }
  setFrame(kRestFrame);
}

void StylingSession::setFrame(int frame)
{
  if (frame != kRestFrame &&
    (!animation_ || frame < 0 || static_cast<std::size_t>(frame) >= animation_->frameCount()))
  {
    throw hair::Error("frame " + std::to_string(frame) + ": the animation has " +
      std::to_string(animation_ ? animation_->frameCount() : 0) + " frames");
  }
  frame_ = frame;
  if (!grower_)
  {
    return;
  }
  if (frame_ == kRestFrame && !grower_->posed())
  {
    return; // the groom is the rest pose's already
  }
  poseGrower();
  regrowAll();
}

void StylingSession::poseGrower()
{
  if (frame_ == kRestFrame)
  {
    if (grower_->posed())
    {
      // The rest positions and the collision surface the grower was made with (makeGrower's):
      // the static grower bit for bit.
      grower_->setPose(surface_.mesh.positions, surface_.collision);
    }
    return;
  }
  // Each frame's collision surface is built once and kept (setPose builds one that does not
  // serve the style's clearance anew).
  std::shared_ptr<const hair::CollisionSurface>& cached =
    frameCollision_.at(static_cast<std::size_t>(frame_));
  grower_->setPose(animation_->pose(static_cast<std::size_t>(frame_)), cached);
  if (grower_->collisionSurface() && cached != grower_->collisionSurface())
  {
    cached = grower_->collisionSurface();
    frameCollisionOrder_.push_back(frame_);
    // Within kFrameCollisionBytes: the surfaces built first go (built again when shown again),
    // never the one in use.
    std::size_t bytes = frameCollisionBytes();
    bool keptCurrent = false;
    while (bytes > kFrameCollisionBytes && !frameCollisionOrder_.empty())
    {
      const int oldest = frameCollisionOrder_.front();
      frameCollisionOrder_.pop_front();
      auto& dropped = frameCollision_.at(static_cast<std::size_t>(oldest));
      if (oldest == frame_)
      {
        keptCurrent = true;
      }
      else if (dropped)
      {
        bytes -= dropped->memoryBytes();
        dropped.reset();
      }
    }
    if (keptCurrent)
    {
      frameCollisionOrder_.push_back(frame_);
    }
  }
}

std::size_t StylingSession::frameCollisionBytes() const
{
  std::size_t bytes = 0;
  for (const auto& surface : frameCollision_)
  {
    bytes += surface ? surface->memoryBytes() : 0;
  }
  return bytes;
}

namespace
{
/// Barycentric coordinates of @p p's projection onto triangle (a, b, c).
glm::vec3 barycentric(const glm::vec3& p,
  const glm::vec3& a,
  const glm::vec3& b,
  const glm::vec3& c)
{
  const glm::vec3 e1 = b - a;
  const glm::vec3 e2 = c - a;
  const glm::vec3 d = p - a;
  const float d11 = glm::dot(e1, e1);
  const float d12 = glm::dot(e1, e2);
  const float d22 = glm::dot(e2, e2);
  const float denominator = d11 * d22 - d12 * d12;
  if (!(std::abs(denominator) > 0.0f))
  {
    return { 1.0f, 0.0f, 0.0f };
  }
  const float v = (d22 * glm::dot(d, e1) - d12 * glm::dot(d, e2)) / denominator;
  const float w = (d11 * glm::dot(d, e2) - d12 * glm::dot(d, e1)) / denominator;
  return { 1.0f - v - w, v, w };
}
} // namespace

namespace
{
/// @p hit on face @p face of mesh @p from, at the same barycentric point of the face on @p to,
/// its normal @p to's face normal on the side @p hit's was of @p from's.
SurfaceHit sameFacePoint(const SurfaceHit& hit,
  const hair::TriangleMesh& from,
  const hair::TriangleMesh& to)
{
  const auto& f = to.faces[hit.face];
  const glm::vec3 b =
    barycentric(hit.position, from.positions[f[0]], from.positions[f[1]], from.positions[f[2]]);
  SurfaceHit out = hit;
  out.position = b.x * to.positions[f[0]] + b.y * to.positions[f[1]] + b.z * to.positions[f[2]];
  const glm::vec3 fromNormal = glm::cross(
    from.positions[f[1]] - from.positions[f[0]], from.positions[f[2]] - from.positions[f[0]]);
  const glm::vec3 toNormal =
    glm::cross(to.positions[f[1]] - to.positions[f[0]], to.positions[f[2]] - to.positions[f[0]]);
  const float length = glm::length(toNormal);
  if (length > 0.0f)
  {
    out.normal = (glm::dot(hit.normal, fromNormal) < 0.0f ? -1.0f : 1.0f) * toNormal / length;
  }
  return out;
}
} // namespace

SurfaceHit StylingSession::restHit(const SurfaceHit& hit) const
{
  if (!grower_ || !grower_->posed() || !brush_ || hit.face >= brush_->mesh().faces.size())
  {
    return hit;
  }
  // The brush's mesh has the same faces on the rest pose.
  return sameFacePoint(hit, grower_->displayMesh(), brush_->mesh());
}

SurfaceHit StylingSession::shownHit(const SurfaceHit& rest) const
{
  if (!grower_ || !grower_->posed() || !brush_ || rest.face >= brush_->mesh().faces.size())
  {
    return rest;
  }
  return sameFacePoint(rest, brush_->mesh(), grower_->displayMesh());
}

glm::vec3 StylingSession::restDirection(std::size_t face, const glm::vec3& direction) const
{
  if (!grower_ || !grower_->posed() || !brush_ || face >= brush_->mesh().faces.size())
  {
    return direction;
  }
  const hair::TriangleMesh& posed = grower_->displayMesh();
  const hair::TriangleMesh& rest = brush_->mesh();
  const auto& f = rest.faces[face];
  // direction ≈ s e1 + t e2 on the posed face (least squares), then s e1 + t e2 at rest.
  const glm::vec3 e1 = posed.positions[f[1]] - posed.positions[f[0]];
  const glm::vec3 e2 = posed.positions[f[2]] - posed.positions[f[0]];
  const float d11 = glm::dot(e1, e1);
  const float d12 = glm::dot(e1, e2);
  const float d22 = glm::dot(e2, e2);
  const float denominator = d11 * d22 - d12 * d12;
  if (!(std::abs(denominator) > 0.0f))
  {
    return direction;
  }
  const float s = (d22 * glm::dot(direction, e1) - d12 * glm::dot(direction, e2)) / denominator;
  const float t = (d11 * glm::dot(direction, e2) - d12 * glm::dot(direction, e1)) / denominator;
  return s * (rest.positions[f[1]] - rest.positions[f[0]]) +
    t * (rest.positions[f[2]] - rest.positions[f[0]]);
}
} // namespace follicle
