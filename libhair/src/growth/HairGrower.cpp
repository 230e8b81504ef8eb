#include "hair/growth/HairGrower.h"

#include "hair/core/Error.h"
#include "hair/core/HugePages.h"
#include "hair/core/Parallel.h"
#include "hair/core/Rng.h"
#include "hair/growth/Cantilever.h"
#include "hair/growth/StrandShape.h"
#include "hair/growth/SurfaceProbe.h"
#include "hair/mapping/Atlas.h"
#include "hair/surface/FaceGrid.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <mutex>
#include <span>
#include <string>
#include <unordered_map>

namespace hair
{
namespace
{
constexpr float kMaxCandidatesPerTexel = 4096.0f; // bounds work on degenerate texture faces
/// How far (in texels) outside a face a texel may be and still be walked for its pores: far
/// more than the rounding of the barycentric test, so culling never changes a strand.
constexpr float kFragmentMargin = 0.01f;

int wrapIndex(int x, int size)
{
  if (x >= 0 && x < size)
  {
    return x; // the common case, without a division
  }
  const int m = x % size;
  return m < 0 ? m + size : m;
}

std::uint32_t stochasticCount(float expected, KeyedRandom& rng)
{
  expected = std::min(expected, kMaxCandidatesPerTexel);
  const float whole = std::floor(expected);
  return static_cast<std::uint32_t>(whole) + (rng.uniform() < expected - whole ? 1u : 0u);
}

/// Area of triangle @p t clipped to the unit square at (x, y) (Sutherland–Hodgman, no heap).
double clippedArea(const std::array<glm::vec2, 3>& t, double x, double y)
{
  std::array<glm::dvec2, 8> poly{ glm::dvec2(t[0]), glm::dvec2(t[1]), glm::dvec2(t[2]) };
  std::size_t count = 3;
  const auto clip = [&](int axis, double bound, bool keepBelow)
  {
    std::array<glm::dvec2, 8> out;
    std::size_t n = 0;
    for (std::size_t i = 0; i < count; ++i)
    {
      const glm::dvec2 a = poly[i];
      const glm::dvec2 b = poly[(i + 1) % count];
      const bool aIn = keepBelow ? a[axis] <= bound : a[axis] >= bound;
      const bool bIn = keepBelow ? b[axis] <= bound : b[axis] >= bound;
      if (aIn)
      {
        out[n++] = a;
      }
      if (aIn != bIn)
      {
        out[n++] = a + (bound - a[axis]) / (b[axis] - a[axis]) * (b - a);
      }
    }
    poly = out;
    count = n; // a triangle clipped by 4 half-planes has at most 7 corners
  };
  clip(0, x, false);
  clip(0, x + 1.0, true);
  clip(1, y, false);
  clip(1, y + 1.0, true);
  double twice = 0.0;
  for (std::size_t i = 0; i < count; ++i)
  {
    const glm::dvec2 a = poly[i];
    const glm::dvec2 b = poly[(i + 1) % count];
    twice += a.x * b.y - b.x * a.y;
  }
  return std::abs(twice) * 0.5;
}

/// The x-extent of triangle @p t within the strip y0 ≤ v ≤ y1 (with a small margin, so that
/// rounding never hides a texel the barycentric test would accept); false when they miss.
bool rowSpan(const std::array<glm::vec2, 3>& t, float y0, float y1, float& xMin, float& xMax)
{
  xMin = std::numeric_limits<float>::max();
  xMax = -xMin;
  for (int i = 0; i < 3; ++i)
  {
    const glm::vec2 a = t[i];
    const glm::vec2 b = t[(i + 1) % 3];
    if (a.y >= y0 && a.y <= y1)
    {
      xMin = std::min(xMin, a.x);
      xMax = std::max(xMax, a.x);
    }
    for (const float bound : { y0, y1 })
    {
      if ((a.y - bound) * (b.y - bound) < 0.0f)
      {
        const float x = a.x + (bound - a.y) / (b.y - a.y) * (b.x - a.x);
        xMin = std::min(xMin, x);
        xMax = std::max(xMax, x);
      }
    }
  }
  xMin -= 1e-3f;
  xMax += 1e-3f;
  return xMin <= xMax;
}

/// False when triangle @p t (in texels) and texel (x, y) are separated by one of the
/// triangle's edges by more than @p margin texels: no point of the texel is inside the
/// triangle, not even one the rounding of the barycentric test would let in. (The box's own
/// axes are the caller's: its texels come from the triangle's bounding box.)
bool triangleMeetsTexel(const std::array<glm::vec2, 3>& t, int x, int y, float margin)
{
  const glm::vec2 lo(static_cast<float>(x), static_cast<float>(y));
  for (int i = 0; i < 3; ++i)
  {
    const glm::vec2 a = t[i];
    const glm::vec2 edge = t[(i + 1) % 3] - a;
    glm::vec2 inward(-edge.y, edge.x);
    if (glm::dot(inward, t[(i + 2) % 3] - a) < 0.0f)
    {
      inward = -inward;
    }
    // The texel corner farthest inwards; the others are no closer to the triangle.
    const glm::vec2 corner(
      lo.x + (inward.x > 0.0f ? 1.0f : 0.0f), lo.y + (inward.y > 0.0f ? 1.0f : 0.0f));
    if (glm::dot(inward, corner - a) < -margin * glm::length(inward))
    {
      return false;
    }
  }
  return true;
}

/// A pore candidate of a texel: its position in the texel and the key of its random stream.
struct Candidate
{
  glm::vec2 offset;
  std::uint64_t key;
};

/// Per-tile scratch, reused across tiles of one thread.
struct TileScratch
{
  std::vector<StrandSeed> seeds;
  std::vector<glm::vec3> colours;
  std::vector<std::uint32_t> texels;
  std::vector<glm::vec2> rootUvs;
  std::vector<glm::vec3> rootNormals;   ///< the tangent plane's normal at each root
  std::vector<glm::vec2> widths;        ///< with a thickness map: root width and tip share
  std::vector<CurlSeed> curls;          ///< with a curl map: each strand's curl
  std::vector<ClumpSeed> clumps;        ///< with a clump map: each strand's clump
  std::vector<std::uint64_t> clumpKeys; ///< with a clump map: its key (0: none)
  // The tile's clump centre strands, each grown once: seeds, nodes, and their index by clump key
  // (kNoCentre: the clump has none, its centre is off the surface or bald).
  std::vector<StrandSeed> centreSeeds;
  std::vector<glm::vec3> centreNodes;
  std::unordered_map<std::uint64_t, std::uint32_t> centreIndex;
  // Per-texel mode: each texel's candidates, drawn once and shared by every face over it.
  std::vector<Candidate> candidates;
  std::vector<std::int32_t> candidateStart; // per texel of the tile; -1 = not drawn yet
  std::vector<std::uint32_t> candidateCount;
  std::vector<float> candidateLength;
  void clear()
  {
    seeds.clear();
    colours.clear();
    texels.clear();
    rootUvs.clear();
    rootNormals.clear();
    widths.clear();
    curls.clear();
    clumps.clear();
    clumpKeys.clear();
    centreSeeds.clear();
    centreIndex.clear();
    candidates.clear();
    candidateStart.assign(
      static_cast<std::size_t>(HairGrower::kTileSize) * HairGrower::kTileSize, -1);
    candidateCount.assign(candidateStart.size(), 0);
    candidateLength.assign(candidateStart.size(), 0.0f);
  }
};
thread_local TileScratch tScratch;

template<typename T>
void assignExact(std::vector<T>& target, const std::vector<T>& source)
{
  target.assign(source.begin(), source.end());
  if (target.capacity() > target.size() + target.size() / 4 + 16)
  {
    target.shrink_to_fit(); // keeps memory per strand bounded after a tile shrinks
  }
}

/// @p direction, raised to at least the angle whose sine is @p sine above the plane of unit
/// normal @p n (a comb lays hair along the skin, never into it); unchanged when it is above.
glm::vec3 limitRootAngle(const glm::vec3& direction, const glm::vec3& n, float sine, float cosine)
{
  const float up = glm::dot(direction, n);
  if (!(sine > 0.0f) || up >= sine)
  {
    return direction;
  }
  glm::vec3 t = direction - up * n;
  const float length = glm::length(t);
  if (length > 1e-6f)
  {
    t /= length;
  }
  else
  {
    // Straight into the skin: any tangent will do, the same one every time.
    t =
      glm::normalize(glm::cross(n, std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
  }
  return cosine * t + sine * n;
}

/// Turns a pore into a strand: the per-strand random draws continue the pore's own stream.
struct StrandFactory
{
  const Style& style;
  int width;
  int height;
  float minRootSine = 0.0f; ///< surface collision: sin and cos of the minimum root angle
  float minRootCosine = 1.0f;

  /// Object-space length for placement texel (x, y) before per-strand jitter; ≤ 0: no hair.
  float baseLength(int x, int y) const
  {
    const GrowthParameters& g = style.growth;
    return style.placement.length(x, y) * g.maxLength +
      style.placement.growthRate(x, y) * g.maxGrowthRate * g.time;
  }

  /// @p direction made unit (@p normal where it vanishes) and raised to the minimum root angle
  /// above the tangent plane of unit normal @p tangentNormal: how a strand leaves the skin.
  glm::vec3 rootDirection(const glm::vec3& direction,
    const glm::vec3& normal,
    const glm::vec3& tangentNormal) const
  {
    const float length = glm::length(direction);
    return limitRootAngle(
      length > 1e-6f ? direction / length : normal, tangentNormal, minRootSine, minRootCosine);
  }

  /// The stiffness map's EI at @p uv, or -1 (the style's stiffness) without a map. Map value 0
  /// is as soft as a strand gets (it hangs along gravity), not unbendable.
  float stiffnessAt(const glm::vec2& uv) const
  {
    return style.stiffnessMap.present()
      ? std::max(style.stiffnessMap.sample(uv.x, uv.y, 0), kMinStiffnessShare) *
        style.growth.maxStiffness
      : -1.0f;
  }

  /// @p normal: the interpolated normal hair grows along; @p tangentNormal: the unit normal of
  /// the surface's tangent plane at the root (the face's), which the root angle is measured from.
  void make(const glm::vec3& root,
    const glm::vec3& normal,
    const glm::vec3& tangentNormal,
    glm::vec2 uv,
    float length,
    std::uint32_t texel,
    KeyedRandom& rng,
    TileScratch& out,
    const glm::mat3* combRotation = nullptr) const
  {
    const GrowthParameters& g = style.growth;
    uv.x -= static_cast<float>(floorToInt(uv.x));
    // Braces: list-initialisation evaluates left to right, so the draws have a fixed order.
    const glm::vec3 jitter{ rng.symmetric(), rng.symmetric(), rng.symmetric() };
    const glm::vec3 comb = style.comb.sample(uv.x, uv.y);
    // Posed, the follicle's tilt and the comb turn with its face (rotated together: at rest the
    // sum is formed as it always was, bit for bit).
    const glm::vec3 direction = rootDirection(combRotation == nullptr
        ? normal + g.directionJitter * jitter + g.combScale * comb
        : normal + *combRotation * (g.directionJitter * jitter + g.combScale * comb),
      normal,
      tangentNormal);
    const float strandLength = length * std::max(0.0f, 1.0f + g.lengthJitter * rng.symmetric());
    const float shade = 1.0f + g.colourJitter * rng.symmetric();
    const glm::vec3 tint{ rng.symmetric(), rng.symmetric(), rng.symmetric() };
    const auto jittered = [&](const glm::vec3& base) {
      return glm::clamp(
        base * shade * (glm::vec3(1.0f) + 0.3f * g.colourJitter * tint), 0.0f, 1.0f);
    };
    glm::vec3 colour = jittered(style.colour.sample(uv.x, uv.y));
    if (style.ageingMap.present())
    {
      // Linear in growth time from the colour map's value to the ageing map's, then held.
      const float t = g.ageingTime > 0.0f ? std::min(1.0f, g.time / g.ageingTime) : 1.0f;
      colour = glm::mix(colour, jittered(style.ageingMap.sampleRgb(uv.x, uv.y)), t);
    }
    if (strandLength <= 0.0f)
    {
      return;
    }
    out.seeds.push_back({ root, direction, strandLength, stiffnessAt(uv) });
    out.colours.push_back(colour);
    out.texels.push_back(texel);
    out.rootUvs.push_back(uv);
    out.rootNormals.push_back(tangentNormal);
    if (style.thicknessMap.present())
    {
      const glm::vec3 thickness = style.thicknessMap.sampleRgb(uv.x, uv.y);
      out.widths.emplace_back(thickness.x * g.maxWidth, thickness.y);
    }
    if (style.curlMap.present())
    {
      // The strand's own stream for its phase and frizz: the pore's, one draw on.
      const glm::vec3 curl = style.curlMap.sampleRgb(uv.x, uv.y);
      out.curls.push_back({ curl.x * g.maxCurlRadius,
        curl.y * g.maxCurlFrequency,
        curl.z * g.maxFrizz,
        rng.nextBits() });
    }
  }
};

/// The factory for @p style, limiting root angles when surface collision is on (@p collides).
StrandFactory makeFactory(const Style& style, int width, int height, bool collides)
{
  StrandFactory factory{ style, width, height };
  if (collides)
  {
    const float angle = glm::radians(style.collision.minRootAngle);
    factory.minRootSine = std::sin(angle);
    factory.minRootCosine = std::cos(angle);
  }
  return factory;
}
} // namespace

HairGrower::HairGrower(const TriangleMesh& mesh,
  const Style& style,
  std::shared_ptr<const Atlas> atlas,
  std::shared_ptr<const CollisionSurface> collision)
  : style_(&style)
  , mesh_(mesh)
{
  validateMesh(mesh_, "surface");
  if (!mesh_.hasNormals())
  {
    mesh_.normals = computeVertexNormals(mesh_);
  }
  restPositions_ = mesh_.positions;
  sourceFaces_ = mesh_.faces;
  const std::vector<std::array<std::uint32_t, 3>>& sourceFaces = sourceFaces_;
  useAtlas(std::move(atlas));
  // Each growth-mesh vertex's source vertex: itself, or, on an atlas's split vertices, the one
  // its faces' corners came from (the atlas keeps the faces and their order).
  sourceVertex_.assign(mesh_.positions.size(), std::numeric_limits<std::uint32_t>::max());
  if (mesh_.faces.size() == sourceFaces.size())
  {
    for (std::size_t f = 0; f < sourceFaces.size(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        sourceVertex_[mesh_.faces[f][c]] = sourceFaces[f][c];
      }
    }
  }
  mapping_ = resolveMapping(style.mapping, mesh_);
  prepareMesh();
  restNormals_ = mesh_.normals;
  resolveVolume();
  resolveCollision(std::move(collision));
}

void HairGrower::setPose(std::span<const glm::vec3> positions,
  std::shared_ptr<const CollisionSurface> collision)
{
  if (parametric_ != nullptr)
  {
    throw Error("a parametric surface cannot be posed: pose its tessellation as a mesh");
  }
  if (positions.size() != restPositions_.size())
  {
    throw Error("the pose has " + std::to_string(positions.size()) + " vertices, the surface " +
      std::to_string(restPositions_.size()) + ": not the same topology");
  }
  for (std::size_t v = 0; v < positions.size(); ++v)
  {
    const glm::vec3& p = positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    {
      throw Error("vertex " + std::to_string(v) + " of the pose is not finite");
    }
  }
  const bool rest = std::equal(positions.begin(),
    positions.end(),
    restPositions_.begin(),
    [](const glm::vec3& a, const glm::vec3& b)
    {
      // Bit for bit, each coordinate (so -0 is not 0 and a NaN never matches).
      return std::bit_cast<std::uint32_t>(a.x) == std::bit_cast<std::uint32_t>(b.x) &&
        std::bit_cast<std::uint32_t>(a.y) == std::bit_cast<std::uint32_t>(b.y) &&
        std::bit_cast<std::uint32_t>(a.z) == std::bit_cast<std::uint32_t>(b.z);
    });
  for (std::size_t v = 0; v < mesh_.positions.size(); ++v)
  {
    if (sourceVertex_[v] >= positions.size())
    {
      throw Error("the growth mesh's vertex " + std::to_string(v) + " has no source vertex");
    }
    mesh_.positions[v] = positions[sourceVertex_[v]];
  }
  if (rest)
  {
    mesh_.normals = restNormals_;
  }
  else
  {
    // On the source's topology, so that an atlas's split vertices share their normal.
    TriangleMesh source;
    source.positions.assign(positions.begin(), positions.end());
    source.faces = sourceFaces_;
    const std::vector<glm::vec3> normals = computeVertexNormals(source);
    for (std::size_t v = 0; v < mesh_.positions.size(); ++v)
    {
      mesh_.normals[v] = normals[sourceVertex_[v]];
    }
  }
  const std::vector<FaceGeometry> geometry = computeFaceGeometry(mesh_);
  // A face's frame: its first edge, its normal, and their cross product.
  const auto frame = [](const glm::vec3& a, const glm::vec3& b, const glm::vec3& n)
  {
    glm::vec3 t = b - a;
    t -= glm::dot(t, n) * n;
    const float length = glm::length(t);
    t = length > 0.0f ? t / length : glm::vec3(1.0f, 0.0f, 0.0f);
    return glm::mat3(t, glm::cross(n, t), n);
  };
  for (TileMesh& tile : tiles_)
  {
    for (FaceRecord& r : tile.faces)
    {
      const auto& face = mesh_.faces[r.id];
      std::array<glm::vec3, 3> restCorner{};
      for (int c = 0; c < 3; ++c)
      {
        restCorner[static_cast<std::size_t>(c)] = restPositions_[sourceVertex_[face[c]]];
        r.position[static_cast<std::size_t>(c)] = mesh_.positions[face[c]];
        r.normal[static_cast<std::size_t>(c)] = mesh_.normals[face[c]];
      }
      r.faceNormal = rest ? restFaceNormals_[r.id] : geometry[r.id].normal;
      r.combRotation = rest ? glm::mat3(1.0f)
                            : frame(r.position[0], r.position[1], r.faceNormal) *
          glm::transpose(frame(restCorner[0], restCorner[1], restFaceNormals_[r.id]));
    }
  }
  posed_ = !rest;
  resolveVolume();
  resolveCollision(std::move(collision));
}

HairGrower::HairGrower(const ParametricSurface& surface,
  const Style& style,
  std::shared_ptr<const Atlas> atlas,
  std::shared_ptr<const CollisionSurface> collision)
  : style_(&style)
  , parametric_(&surface)
  , analytic_(style.mapping.kind == MappingKind::Parametric)
  , mesh_(surface.tessellate())
{
  useAtlas(std::move(atlas));
  mapping_ = resolveMapping(style.mapping, mesh_);
  if (analytic_)
  {
    width_ = style.placement.width();
    height_ = style.placement.height();
    if (width_ <= 0 || height_ <= 0)
    {
      throw Error("the style has an empty placement map");
    }
    tilesX_ = (width_ + kTileSize - 1) / kTileSize;
    tilesY_ = (height_ + kTileSize - 1) / kTileSize;
  }
  else
  {
    prepareMesh();
  }
  resolveVolume();
  resolveCollision(std::move(collision));
}

HairGrower::~HairGrower() = default;

void HairGrower::useAtlas(std::shared_ptr<const Atlas> candidate)
{
  const MappingParameters& m = style_->mapping;
  if (m.kind != MappingKind::Atlas)
  {
    return;
  }
  for (const std::shared_ptr<const Atlas>& a : { std::move(candidate), style_->atlas })
  {
    if (a && a->parameters == m.atlas && atlasFits(*a, mesh_))
    {
      atlas_ = a;
      break;
    }
  }
  if (!atlas_)
  {
    atlas_ = std::make_shared<const Atlas>(computeAtlas(mesh_, m.atlas));
    atlasComputed_ = true;
  }
  mesh_ = atlasGrowthMesh(*atlas_, mesh_);
}

inline bool HairGrower::onFace(const FaceRecord& r,
  const glm::vec2& e1,
  const glm::vec2& e2,
  const glm::vec2& q,
  glm::vec2& b)
{
  const glm::vec2 e = q - r.uv[0];
  const float b1 = (e.x * e2.y - e2.x * e.y) * r.inverseDenominator;
  const float b2 = (e1.x * e.y - e.x * e1.y) * r.inverseDenominator;
  const float b0 = 1.0f - b1 - b2;
  b = glm::vec2(b1, b2);
  return !(b0 < 0.0f) & !(b1 < 0.0f) & !(b2 < 0.0f); // no branch
}

inline void HairGrower::placeOnFace(const FaceRecord& r,
  const glm::vec2& b,
  glm::vec3& position,
  glm::vec3& normal)
{
  const float b1 = b.x;
  const float b2 = b.y;
  const float b0 = 1.0f - b1 - b2;
  position = b0 * r.position[0] + b1 * r.position[1] + b2 * r.position[2];
  normal = b0 * r.normal[0] + b1 * r.normal[1] + b2 * r.normal[2];
  const float normalLength = glm::length(normal);
  normal = normalLength > 1e-6f ? normal / normalLength : r.faceNormal;
}

bool HairGrower::pointOnFace(const FaceRecord& r,
  const glm::vec2& e1,
  const glm::vec2& e2,
  const glm::vec2& q,
  glm::vec3& position,
  glm::vec3& normal)
{
  glm::vec2 b;
  if (!onFace(r, e1, e2, q, b))
  {
    return false;
  }
  placeOnFace(r, b, position, normal);
  return true;
}

void HairGrower::prepareMesh()
{
  width_ = style_->placement.width();
  height_ = style_->placement.height();
  if (width_ <= 0 || height_ <= 0)
  {
    throw Error("the style has an empty placement map");
  }
  tilesX_ = (width_ + kTileSize - 1) / kTileSize;
  tilesY_ = (height_ + kTileSize - 1) / kTileSize;
  const bool wraps = mapping_.wrapsU();
  const std::vector<FaceTexCoords> tex = computeFaceTexCoords(mesh_, mapping_);
  const std::vector<FaceGeometry> geometry = computeFaceGeometry(mesh_);
  std::vector<FaceRecord> faces(mesh_.faces.size());
  restFaceNormals_.assign(mesh_.faces.size(), glm::vec3(0.0f));
  std::vector<std::vector<std::uint32_t>> tileFaces(static_cast<std::size_t>(tilesX_) * tilesY_);
  const glm::vec2 scale(static_cast<float>(width_), static_cast<float>(height_));
  std::vector<int> lastFaceInTile(tileFaces.size(), -1);
  double surfaceArea = 0.0;
  double texelArea = 0.0;
  for (std::size_t f = 0; f < mesh_.faces.size(); ++f)
  {
    FaceRecord& r = faces[f];
    r.id = static_cast<std::uint32_t>(f);
    for (int c = 0; c < 3; ++c)
    {
      r.uv[c] = tex[f].uv[c] * scale;
      r.position[c] = mesh_.positions[mesh_.faces[f][c]];
      r.normal[c] = mesh_.normals[mesh_.faces[f][c]];
    }
    r.faceNormal = geometry[f].normal;
    restFaceNormals_[f] = geometry[f].normal;
    const glm::vec2 e1 = r.uv[1] - r.uv[0];
    const glm::vec2 e2 = r.uv[2] - r.uv[0];
    const float twiceArea = e1.x * e2.y - e2.x * e1.y;
    if (!std::isfinite(twiceArea) || std::abs(twiceArea) < 1e-12f || geometry[f].area <= 0.0f)
    {
      continue; // degenerate in texture space: no texel can hold a pore of it
    }
    r.inverseDenominator = 1.0f / twiceArea;
    r.areaRatio = geometry[f].area / (0.5f * std::abs(twiceArea));
    surfaceArea += geometry[f].area;
    texelArea += 0.5 * std::abs(static_cast<double>(twiceArea));
    const glm::vec2 lo = glm::min(r.uv[0], glm::min(r.uv[1], r.uv[2]));
    const glm::vec2 hi = glm::max(r.uv[0], glm::max(r.uv[1], r.uv[2]));
    r.x0 = static_cast<int>(std::floor(lo.x));
    r.x1 = static_cast<int>(std::floor(hi.x));
    r.y0 = std::max(0, static_cast<int>(std::floor(lo.y)));
    r.y1 = std::min(height_ - 1, static_cast<int>(std::floor(hi.y)));
    if (!wraps)
    {
      r.x0 = std::max(0, r.x0);
      r.x1 = std::min(width_ - 1, r.x1);
    }
    else if (r.x1 - r.x0 >= width_)
    {
      r.x1 = r.x0 + width_ - 1;
    }
    if (r.x0 > r.x1 || r.y0 > r.y1)
    {
      continue; // entirely off the map
    }
    for (int ty = r.y0 / kTileSize; ty <= r.y1 / kTileSize; ++ty)
    {
      for (int x = r.x0; x <= r.x1; ++x)
      {
        const std::size_t tile =
          static_cast<std::size_t>(ty) * tilesX_ + wrapIndex(x, width_) / kTileSize;
        if (lastFaceInTile[tile] != static_cast<int>(f))
        {
          lastFaceInTile[tile] = static_cast<int>(f);
          tileFaces[tile].push_back(static_cast<std::uint32_t>(f));
        }
      }
    }
  }

  texelSize_ = texelArea > 0.0 ? static_cast<float>(std::sqrt(surfaceArea / texelArea)) : 1.0f;

  // Every (face, texel) pair that may hold a pore of the face, per tile, in the canonical order
  // (face, row, column): growth walks these and nothing else.
  tiles_.assign(tileFaces.size(), {});
  for (std::size_t tile = 0; tile < tileFaces.size(); ++tile)
  {
    const int tileX = static_cast<int>(tile % static_cast<std::size_t>(tilesX_));
    const int ty0 = static_cast<int>(tile / static_cast<std::size_t>(tilesX_)) * kTileSize;
    const int ty1 = std::min(height_, ty0 + kTileSize) - 1;
    TileMesh& out = tiles_[tile];
    for (const std::uint32_t f : tileFaces[tile])
    {
      const FaceRecord& r = faces[f];
      const auto local = static_cast<std::uint32_t>(out.faces.size());
      const std::size_t fragmentsBefore = out.fragments.size();
      for (int y = std::max(r.y0, ty0); y <= std::min(r.y1, ty1); ++y)
      {
        // Only the texels of this row that the triangle reaches: faces stretched by a mapping
        // (near a cylinder's axis) have wide boxes but thin rows.
        int xBegin = r.x0;
        int xEnd = r.x1;
        if (xEnd - xBegin > 2)
        {
          float spanMin = 0.0f;
          float spanMax = 0.0f;
          if (!rowSpan(r.uv, static_cast<float>(y), static_cast<float>(y + 1), spanMin, spanMax))
          {
            continue;
          }
          xBegin = std::max(xBegin, floorToInt(spanMin));
          xEnd = std::min(xEnd, floorToInt(spanMax));
        }
        for (int x = xBegin; x <= xEnd; ++x)
        {
          if (wrapIndex(x, width_) / kTileSize == tileX &&
            triangleMeetsTexel(r.uv, x, y, kFragmentMargin))
          {
            out.fragments.push_back({ local, x, y });
          }
        }
      }
      if (out.fragments.size() > fragmentsBefore)
      {
        out.faces.push_back(r);
      }
    }
    out.faces.shrink_to_fit();
    out.fragments.shrink_to_fit();
  }
}

void HairGrower::resolveVolume()
{
  switch (style_->volume.kind)
  {
    case VolumeKind::None:
      volume_.reset();
      break;
    case VolumeKind::Explicit:
      volume_ = style_->volume.volume;
      break;
    case VolumeKind::Fitted:
      if (parametric_ != nullptr && parametric_->exactVolume())
      {
        volume_ = parametric_->exactVolume(); // the volume fits the surface exactly
      }
      else
      {
        volume_ = fitBoundingEllipsoid(mesh_.positions, style_->volume.fitScale);
      }
      break;
  }
}

glm::vec3 HairGrower::nearestFaceNormal(const glm::vec3& p) const
{
  float best = std::numeric_limits<float>::max();
  glm::vec3 normal(0.0f, 0.0f, 1.0f);
  for (const auto& f : mesh_.faces)
  {
    const glm::vec3 a = mesh_.positions[f[0]];
    const glm::vec3 b = mesh_.positions[f[1]];
    const glm::vec3 c = mesh_.positions[f[2]];
    const glm::vec3 d = closestPointOnTriangle(p, a, b, c) - p;
    const float distance = glm::dot(d, d);
    const glm::vec3 n = glm::cross(b - a, c - a);
    if (distance < best && glm::dot(n, n) > 0.0f)
    {
      best = distance;
      normal = glm::normalize(n);
    }
  }
  return normal;
}

void HairGrower::resolveCollision(std::shared_ptr<const CollisionSurface> collision)
{
  const SurfaceCollisionParameters& c = style_->collision;
  collider_ = SurfaceCollider{};
  collision_.reset();
  if (!c.enabled)
  {
    return;
  }
  if (!collision || !collision->serves(c.offset))
  {
    CollisionSurfaceOptions options;
    options.offset = c.offset;
    collision = parametric_ ? CollisionSurface::fromSurface(*parametric_, options)
                            : CollisionSurface::fromMesh(mesh_, options);
  }
  collision_ = std::move(collision);
  collider_.field = collision_->field().view();
  collider_.exact = collision_.get();
  collider_.offset = collision_->resolveOffset(c.offset);
  collider_.rampSlope = std::sin(glm::radians(c.minRootAngle));
}

Groom HairGrower::grow(int threads) const
{
  Groom groom(style_->growth.segments + 1, tilesX_, tilesY_, kTileSize);
  parallelFor(groom.tileCount(), threads, [&](std::size_t i) { growTile(i, groom.tile(i)); });
  return groom;
}

Groom HairGrower::grow(int threads, CollisionCounts& counts) const
{
  Groom groom(style_->growth.segments + 1, tilesX_, tilesY_, kTileSize);
  std::mutex mutex;
  parallelFor(groom.tileCount(),
    threads,
    [&](std::size_t i)
    {
      CollisionCounts tile;
      growTile(i, groom.tile(i), &tile);
      const std::lock_guard lock(mutex);
      counts.pushed += tile.pushed;
      counts.draped += tile.draped;
      counts.exact += tile.exact;
      counts.lengthBroken += tile.lengthBroken;
    });
  return groom;
}

Groom HairGrower::emptyGroom() const
{
  return { style_->growth.segments + 1, tilesX_, tilesY_, kTileSize };
}

void HairGrower::regrowTiles(Groom& groom, const std::vector<std::size_t>& tiles, int threads) const
{
  if (groom.nodesPerStrand() != style_->growth.segments + 1 || groom.tilesX() != tilesX_ ||
    groom.tilesY() != tilesY_)
  {
    groom = grow(threads); // segments or resolution changed: nothing of the old groom fits
    return;
  }
  // A few tiles (a brush stamp's) cannot keep every thread busy: their strands are bent in
  // chunks the threads share as well.
  const int workers = threads > 0 ? threads : defaultThreadCount();
  const int strandThreads = tiles.size() < 4 * static_cast<std::size_t>(workers) ? workers : 1;
  parallelFor(tiles.size(),
    threads,
    [&](std::size_t i) { growTile(tiles[i], groom.tile(tiles[i]), nullptr, strandThreads); });
}

void HairGrower::regrowAll(Groom& groom, int threads) const
{
  std::vector<std::size_t> all(groom.tileCount());
  for (std::size_t i = 0; i < all.size(); ++i)
  {
    all[i] = i;
  }
  regrowTiles(groom, all, threads);
}

std::vector<std::size_t> HairGrower::regrow(Groom& groom, const TexelRect& rect, int threads) const
{
  std::vector<std::size_t> tiles = tilesCovering(rect);
  regrowTiles(groom, tiles, threads);
  return tiles;
}

std::vector<std::size_t> HairGrower::tilesCovering(const TexelRect& rect) const
{
  std::vector<char> hit(static_cast<std::size_t>(tilesX_) * tilesY_, 0);
  const bool wraps = isAnalytic() ? parametric_->wrapsU() : mapping_.wrapsU();
  const int y0 = std::max(0, rect.y0);
  const int y1 = std::min(height_, rect.y1);
  int x0 = rect.x0;
  int x1 = rect.x1;
  if (!wraps)
  {
    x0 = std::max(0, x0);
    x1 = std::min(width_, x1);
  }
  else if (x1 - x0 > width_)
  {
    x1 = x0 + width_;
  }
  for (int y = y0; y < y1; y += 1)
  {
    for (int x = x0; x < x1; ++x)
    {
      hit[static_cast<std::size_t>(y / kTileSize) * tilesX_ + wrapIndex(x, width_) / kTileSize] = 1;
    }
  }
  std::vector<std::size_t> tiles;
  for (std::size_t i = 0; i < hit.size(); ++i)
  {
    if (hit[i])
    {
      tiles.push_back(i);
    }
  }
  return tiles;
}

TexelRect HairGrower::placementRectForMapRect(const TexelRect& rect, int width, int height) const
{
  const auto scaleDown = [](int v, int from, int to)
  { return static_cast<int>(std::floor(static_cast<double>(v) * to / from)); };
  const auto scaleUp = [](int v, int from, int to)
  { return static_cast<int>(std::ceil(static_cast<double>(v) * to / from)); };
  return { scaleDown(rect.x0, width, width_),
    scaleDown(rect.y0, height, height_),
    scaleUp(rect.x1, width, width_),
    scaleUp(rect.y1, height, height_) };
}

void HairGrower::placeTile(std::size_t tile) const
{
  TileScratch& scratch = tScratch;
  scratch.clear();
  if (tile == static_cast<std::size_t>(tilesX_) * tilesY_)
  {
    const StrandFactory factory = makeFactory(*style_, width_, height_, collision_ != nullptr);
    for (const SingleStrand& s : style_->singleStrands)
    {
      const float len = glm::length(s.direction);
      glm::vec3 direction = len > 0.0f ? s.direction / len : glm::vec3(0, 0, 1);
      // The tangent plane at a point the user picked: the nearest face's.
      glm::vec3 normal = collision_ ? collision_->exact(s.root).normal : nearestFaceNormal(s.root);
      direction = limitRootAngle(direction, normal, factory.minRootSine, factory.minRootCosine);
      scratch.seeds.push_back({ s.root, direction, s.length });
      scratch.colours.push_back(s.colour);
      scratch.texels.push_back(Groom::kSingleStrandTexel);
      scratch.rootUvs.emplace_back(std::numeric_limits<float>::quiet_NaN());
      scratch.rootNormals.push_back(normal);
      if (style_->curlMap.present())
      {
        scratch.curls.emplace_back(); // single strands have no texel of the curl map: straight
      }
    }
  }
  else
  {
    const int tileX = static_cast<int>(tile % tilesX_);
    const int tileY = static_cast<int>(tile / tilesX_);
    if (isAnalytic())
    {
      growParametricTile(tileX, tileY);
    }
    else
    {
      growMeshTile(tileX, tileY);
    }
  }
}

std::vector<glm::vec3> HairGrower::rootNormals(std::size_t tile) const
{
  placeTile(tile);
  return tScratch.rootNormals;
}

void HairGrower::growTile(std::size_t tile,
  StrandTile& out,
  CollisionCounts* counts,
  int strandThreads) const
{
  placeTile(tile);
  TileScratch& scratch = tScratch;

  const GrowthParameters& g = style_->growth;
  CantileverParameters cantilever;
  cantilever.segments = g.segments;
  cantilever.stiffness = g.stiffness;
  cantilever.continuous = g.bendModel == BendModel::Continuous;
  cantilever.perStrandStiffness = style_->stiffnessMap.present();
  cantilever.gravity = g.gravity;
  cantilever.gravityDirection = g.gravityDirection;
  cantilever.volume = volume_ ? &*volume_ : nullptr;
  cantilever.surface = collision_ ? &collider_ : nullptr;

  const std::size_t nodesPerStrand = static_cast<std::size_t>(g.segments) + 1;
  const std::size_t nodeCount = scratch.seeds.size() * nodesPerStrand;
  if (nodeCount > out.nodes.capacity())
  {
    // Fresh memory, not a copy of the old nodes; on huge pages where it is big (a dense groom's
    // tile: first touches were most of its grow).
    std::vector<glm::vec3>().swap(out.nodes);
    out.nodes.reserve(nodeCount);
    adviseHugePages(out.nodes.data(), out.nodes.capacity() * sizeof(glm::vec3));
  }
  out.nodes.resize(nodeCount);
  if (out.nodes.capacity() > out.nodes.size() + out.nodes.size() / 4 + 64)
  {
    out.nodes.shrink_to_fit();
  }
  // Chunks of whole strand groups (the kernel's 16 lanes) give the same groups, so the same
  // strands, as one call.
  constexpr std::size_t kChunk = 128;
  static_assert(kChunk % (2 * static_cast<std::size_t>(kSurfaceLanes)) == 0,
    "a chunk holds whole strand groups");
  const std::size_t chunks = (scratch.seeds.size() + kChunk - 1) / kChunk;
  if (strandThreads > 1 && counts == nullptr && chunks > 1)
  {
    const std::span<const StrandSeed> seeds(scratch.seeds);
    parallelFor(chunks,
      strandThreads,
      [&](std::size_t c)
      {
        const std::size_t from = c * kChunk;
        growCantileverStrands(seeds.subspan(from, std::min(kChunk, seeds.size() - from)),
          cantilever,
          out.nodes.data() + from * nodesPerStrand);
      });
  }
  else
  {
    growCantileverStrands(scratch.seeds, cantilever, out.nodes.data(), counts);
  }
  ClumpInput clumps;
  if (style_->clumpMap.present())
  {
    // Each clump's centre strand, grown like the others (not counted), then the members.
    assignClumps();
    scratch.centreNodes.resize(scratch.centreSeeds.size() * nodesPerStrand);
    growCantileverStrands(scratch.centreSeeds, cantilever, scratch.centreNodes.data());
    clumps.clumps = scratch.clumps;
    clumps.centres = scratch.centreNodes.data();
  }
  if (style_->curlMap.present() || style_->clumpMap.present())
  {
    // Drawn to the clump's centre strand, then a helix around that centre line: collision and
    // all.
    CurlParameters shape;
    shape.segments = g.segments;
    shape.volume = cantilever.volume;
    shape.surface = cantilever.surface;
    shapeStrands(scratch.seeds, scratch.curls, shape, out.nodes.data(), clumps);
  }
  assignExact(out.colours, scratch.colours);
  assignExact(out.texels, scratch.texels);
  assignExact(out.rootUvs, scratch.rootUvs);
  assignExact(out.widths, scratch.widths);
  assignExact(out.clumps, scratch.clumpKeys);
  out.lengths.resize(scratch.seeds.size());
  for (std::size_t i = 0; i < scratch.seeds.size(); ++i)
  {
    out.lengths[i] = scratch.seeds[i].length;
  }
  if (out.lengths.capacity() > out.lengths.size() + out.lengths.size() / 4 + 16)
  {
    out.lengths.shrink_to_fit();
  }
  ++out.revision;
}

void HairGrower::growMeshTile(int tileX, int tileY) const
{
  TileScratch& scratch = tScratch;
  const GrowthParameters& g = style_->growth;
  const StrandFactory factory = makeFactory(*style_, width_, height_, collision_ != nullptr);
  const bool perArea = g.densityMode == DensityMode::PerArea;
  const int ty0 = tileY * kTileSize;
  const std::size_t tile = static_cast<std::size_t>(tileY) * tilesX_ + tileX;
  const glm::vec2 inverseSize(
    1.0f / static_cast<float>(width_), 1.0f / static_cast<float>(height_));

  const TileMesh& tileMesh = tiles_[tile];
  for (const Fragment& fragment : tileMesh.fragments)
  {
    const FaceRecord& r = tileMesh.faces[fragment.face];
    const std::uint32_t f = r.id;
    const glm::vec2 e1 = r.uv[1] - r.uv[0];
    const glm::vec2 e2 = r.uv[2] - r.uv[0];
    const int x = fragment.x;
    const int y = fragment.y;
    const int wx = wrapIndex(x, width_);
    const auto texel = static_cast<std::uint32_t>(y * width_ + wx);
    const Candidate* candidates = nullptr;
    std::uint32_t count = 0;
    float length = 0.0f;
    if (perArea)
    {
      const float density = style_->placement.density(wx, y);
      length = factory.baseLength(wx, y);
      if (density <= 0.0f || length <= 0.0f)
      {
        continue;
      }
      // Each face draws its own pores, in proportion to its object-space area.
      const std::uint64_t key = hashKey(hashKey(g.seed, texel), 0x100000000ull + f);
      KeyedRandom countRng(key);
      count = stochasticCount(g.maxDensity * density * r.areaRatio, countRng);
      scratch.candidates.resize(count);
      for (std::uint32_t k = 0; k < count; ++k)
      {
        const std::uint64_t poreKey = hashKey(key, k + 1);
        KeyedRandom rng(poreKey);
        const float u = rng.uniform();
        scratch.candidates[k] = { glm::vec2(u, rng.uniform()), poreKey };
      }
      candidates = scratch.candidates.data();
    }
    else
    {
      // The texel's pores are shared by every face over it; each face keeps those inside
      // it. Drawn (with the texel's length) once per tile and texel, not once per face.
      const std::size_t local = static_cast<std::size_t>(y - ty0) * kTileSize +
        static_cast<std::size_t>(wx - tileX * kTileSize);
      if (scratch.candidateStart[local] < 0)
      {
        const float density = style_->placement.density(wx, y);
        const float texelLength = factory.baseLength(wx, y);
        std::uint32_t n = 0;
        scratch.candidateStart[local] = static_cast<std::int32_t>(scratch.candidates.size());
        if (density > 0.0f && texelLength > 0.0f)
        {
          const std::uint64_t texelKey = hashKey(g.seed, texel);
          KeyedRandom countRng(texelKey);
          n = stochasticCount(g.maxDensity * density, countRng);
          for (std::uint32_t k = 0; k < n; ++k)
          {
            const std::uint64_t poreKey = hashKey(texelKey, k + 1);
            KeyedRandom rng(poreKey);
            const float u = rng.uniform();
            scratch.candidates.push_back({ glm::vec2(u, rng.uniform()), poreKey });
          }
        }
        scratch.candidateCount[local] = n;
        scratch.candidateLength[local] = texelLength;
      }
      count = scratch.candidateCount[local];
      if (count == 0)
      {
        continue;
      }
      candidates = scratch.candidates.data() + scratch.candidateStart[local];
      length = scratch.candidateLength[local];
    }
    const glm::vec2 corner(static_cast<float>(x), static_cast<float>(y));
    for (std::uint32_t chunk = 0; chunk < count; chunk += 64)
    {
      // Which of the texel's pores lie on the face, all tested before any is placed: on a fine
      // mesh most are on another face, and a branch per pore would mostly mispredict.
      const std::uint32_t end = std::min(count, chunk + 64);
      std::uint64_t on = 0;
      std::array<glm::vec2, 64> barycentric;
      for (std::uint32_t k = chunk; k < end; ++k)
      {
        on |= static_cast<std::uint64_t>(
                onFace(r, e1, e2, corner + candidates[k].offset, barycentric[k - chunk]))
          << (k - chunk);
      }
      for (; on != 0; on &= on - 1)
      {
        const auto bit = static_cast<std::uint32_t>(std::countr_zero(on));
        const std::uint32_t k = chunk + bit;
        glm::vec3 root;
        glm::vec3 normal;
        placeOnFace(r, barycentric[bit], root, normal);
        // The strand's own draws continue the pore's stream after its two position draws.
        KeyedRandom rng(candidates[k].key, 2);
        factory.make(root,
          normal,
          r.faceNormal,
          (corner + candidates[k].offset) * inverseSize,
          length,
          texel,
          rng,
          scratch,
          posed_ ? &r.combRotation : nullptr);
      }
    }
  }
}

void HairGrower::growParametricTile(int tileX, int tileY) const
{
  TileScratch& scratch = tScratch;
  const GrowthParameters& g = style_->growth;
  const StrandFactory factory = makeFactory(*style_, width_, height_, collision_ != nullptr);
  const float du = 1.0f / static_cast<float>(width_);
  const float dv = 1.0f / static_cast<float>(height_);
  for (int y = tileY * kTileSize; y < std::min(height_, (tileY + 1) * kTileSize); ++y)
  {
    for (int x = tileX * kTileSize; x < std::min(width_, (tileX + 1) * kTileSize); ++x)
    {
      const float density = style_->placement.density(x, y);
      const float length = factory.baseLength(x, y);
      if (density <= 0.0f || length <= 0.0f)
      {
        continue;
      }
      const auto texel = static_cast<std::uint32_t>(y * width_ + x);
      const std::uint64_t key = hashKey(g.seed, texel);
      KeyedRandom countRng(key);
      const std::uint32_t count = stochasticCount(parametricTexelRate(x, y), countRng);
      for (std::uint32_t k = 0; k < count; ++k)
      {
        KeyedRandom rng(hashKey(key, k + 1));
        const float ru = rng.uniform(); // two statements: argument order is unspecified
        const float rv = rng.uniform();
        const glm::vec2 uv((static_cast<float>(x) + ru) * du, (static_cast<float>(y) + rv) * dv);
        const SurfacePoint p = parametric_->evaluate(uv.x, uv.y);
        factory.make(p.position, p.normal, p.normal, uv, length, texel, rng, scratch);
      }
    }
  }
}

std::optional<StrandSeed> HairGrower::clumpCentre(const glm::vec2& texel) const
{
  const int tx = std::clamp(floorToInt(texel.x), 0, width_ - 1);
  const int ty = std::clamp(floorToInt(texel.y), 0, height_ - 1);
  const StrandFactory factory = makeFactory(*style_, width_, height_, collision_ != nullptr);
  const float length = factory.baseLength(tx, ty);
  if (!(length > 0.0f))
  {
    return std::nullopt;
  }
  const glm::vec2 uv(texel.x / static_cast<float>(width_), texel.y / static_cast<float>(height_));
  glm::vec3 root(0.0f);
  glm::vec3 normal(0.0f);
  glm::vec3 tangentNormal(0.0f);
  glm::mat3 combRotation(1.0f);
  bool found = false;
  if (isAnalytic())
  {
    const SurfacePoint p = parametric_->evaluate(uv.x, uv.y);
    root = p.position;
    normal = p.normal;
    tangentNormal = p.normal;
    found = true;
  }
  else
  {
    // The first face over the centre's texel (canonical order) whose triangle holds it.
    const TileMesh& tileMesh =
      tiles_[static_cast<std::size_t>(ty / kTileSize) * tilesX_ + tx / kTileSize];
    for (const Fragment& fragment : tileMesh.fragments)
    {
      if (fragment.y != ty || wrapIndex(fragment.x, width_) != tx)
      {
        continue;
      }
      const FaceRecord& r = tileMesh.faces[fragment.face];
      const glm::vec2 q(texel.x + static_cast<float>(fragment.x - tx), texel.y);
      const glm::vec2 e1 = r.uv[1] - r.uv[0];
      const glm::vec2 e2 = r.uv[2] - r.uv[0];
      if (!pointOnFace(r, e1, e2, q, root, normal))
      {
        continue;
      }
      tangentNormal = r.faceNormal;
      combRotation = posed_ ? r.combRotation : glm::mat3(1.0f);
      found = true;
      break;
    }
  }
  if (!found)
  {
    return std::nullopt;
  }
  // The pore's rules without its random draws: normal + comb, limited above the skin.
  glm::vec3 comb = style_->comb.sample(uv.x, uv.y);
  if (posed_)
  {
    comb = combRotation * comb;
  }
  return StrandSeed{ root,
    factory.rootDirection(normal + style_->growth.combScale * comb, normal, tangentNormal),
    length,
    factory.stiffnessAt(uv) };
}

void HairGrower::assignClumps() const
{
  TileScratch& scratch = tScratch;
  const GrowthParameters& g = style_->growth;
  constexpr std::uint32_t kNoCentre = std::numeric_limits<std::uint32_t>::max();
  scratch.clumps.assign(scratch.seeds.size(), ClumpSeed{});
  scratch.clumpKeys.assign(scratch.seeds.size(), 0);
  std::optional<ClumpFinder> finder;
  float gridCell = -1.0f;
  struct RecentClump
  {
    std::uint64_t key = 0;
    std::uint32_t centre = kNoCentre;
  };
  std::array<RecentClump, 32> recentClumps{};
  for (std::size_t i = 0; i < scratch.seeds.size(); ++i)
  {
    const glm::vec2 uv = scratch.rootUvs[i];
    if (std::isnan(uv.x))
    {
      continue; // a single strand: no texel of the clump map
    }
    const glm::vec3 clump = style_->clumpMap.sampleRgb(uv.x, uv.y);
    const float strength = std::min(clump.x, 1.0f);
    const float radius = clump.y * g.maxClumpRadius;
    if (!(strength > 0.0f) || !(radius > 0.0f))
    {
      continue;
    }
    const float cell = 2.0f * radius / texelSize_;
    if (cell != gridCell)
    {
      finder.emplace(makeClumpGrid(cell, width_, height_, mapping_.wrapsU(), g.seed), width_);
      gridCell = cell;
    }
    const glm::vec2 texel(uv.x * static_cast<float>(width_), uv.y * static_cast<float>(height_));
    const ClumpCell member = finder->find(texel);
    // The clumps met lately first: a tile's strands come face by face, back and forth between
    // a few clumps.
    RecentClump& recent = recentClumps[member.key % recentClumps.size()];
    std::uint32_t centre = recent.centre;
    if (recent.centre == kNoCentre || recent.key != member.key)
    {
      const auto [it, added] = scratch.centreIndex.try_emplace(member.key, kNoCentre);
      if (added)
      {
        if (const std::optional<StrandSeed> seed = clumpCentre(member.centre))
        {
          it->second = static_cast<std::uint32_t>(scratch.centreSeeds.size());
          scratch.centreSeeds.push_back(*seed);
        }
      }
      centre = it->second;
      recent = { member.key, centre };
    }
    // Across an atlas's chart border the centre may be far away on the surface: not its clump.
    if (centre == kNoCentre ||
      glm::length(scratch.centreSeeds[centre].root - scratch.seeds[i].root) > 3.0f * radius)
    {
      continue;
    }
    scratch.clumps[i] = { strength, centre };
    scratch.clumpKeys[i] = member.key;
  }
}

float HairGrower::parametricTexelRate(int x, int y) const
{
  const GrowthParameters& g = style_->growth;
  float rate = g.maxDensity * style_->placement.density(x, y);
  if (g.densityMode == DensityMode::PerArea)
  {
    // Strands per unit area × the texel's patch area, |∂P/∂u × ∂P/∂v| du dv at its centre.
    const float du = 1.0f / static_cast<float>(width_);
    const float dv = 1.0f / static_cast<float>(height_);
    const SurfacePoint c = parametric_->evaluate(
      (static_cast<float>(x) + 0.5f) * du, (static_cast<float>(y) + 0.5f) * dv);
    rate *= glm::length(glm::cross(c.dPdu, c.dPdv)) * du * dv;
  }
  return rate;
}

double HairGrower::expectedStrandCount() const
{
  const GrowthParameters& g = style_->growth;
  const bool perArea = g.densityMode == DensityMode::PerArea;
  const StrandFactory factory{ *style_, width_, height_ };
  double total = 0.0;
  if (isAnalytic())
  {
    for (int y = 0; y < height_; ++y)
    {
      for (int x = 0; x < width_; ++x)
      {
        if (factory.baseLength(x, y) > 0.0f)
        {
          total += parametricTexelRate(x, y);
        }
      }
    }
    return total;
  }
  // Each (face, texel) pair that can hold pores is one fragment of one tile.
  for (const TileMesh& tileMesh : tiles_)
  {
    for (const Fragment& fragment : tileMesh.fragments)
    {
      const FaceRecord& r = tileMesh.faces[fragment.face];
      const int wx = wrapIndex(fragment.x, width_);
      const float density = style_->placement.density(wx, fragment.y);
      if (density <= 0.0f || factory.baseLength(wx, fragment.y) <= 0.0f)
      {
        continue;
      }
      const double rate = g.maxDensity * density * (perArea ? r.areaRatio : 1.0f);
      total += rate * clippedArea(r.uv, fragment.x, fragment.y);
    }
  }
  return total;
}

} // namespace hair
