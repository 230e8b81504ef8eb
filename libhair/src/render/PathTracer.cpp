// The path tracer of PathTracer.h on Embree 3.
#include "hair/render/PathTracer.h"

#include "hair/core/Error.h"
#include "hair/core/Parallel.h"
#include "hair/core/Rng.h"
#include "hair/growth/Groom.h"
#include "hair/render/Fibre.h"
#include "hair/render/HairBsdf.h"
#include "hair/surface/TriangleMesh.h"

#include <embree3/rtcore.h>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <string>

namespace hair
{
namespace
{
constexpr float kPi = std::numbers::pi_v<float>;
constexpr int kTile = 16;
constexpr unsigned kNoStrand = std::numeric_limits<unsigned>::max();

struct DeviceDeleter
{
  void operator()(RTCDeviceTy* device) const { rtcReleaseDevice(device); }
};
struct SceneDeleter
{
  void operator()(RTCSceneTy* scene) const { rtcReleaseScene(scene); }
};

/// The intersect context of one ray: Embree's, then the strand the ray leaves, whose own
/// segments the filter ignores (a fibre is a far-field scatterer: light leaving it does not
/// meet it again).
struct RayContext
{
  RTCIntersectContext embree{};
  unsigned ignoredStrand = kNoStrand;
  unsigned segmentsPerStrand = 1;
};

void ignoreOwnStrand(const RTCFilterFunctionNArguments* args)
{
  const auto* context = reinterpret_cast<const RayContext*>(args->context);
  if (context->ignoredStrand == kNoStrand)
  {
    return;
  }
  for (unsigned i = 0; i < args->N; ++i)
  {
    if (args->valid[i] != 0 &&
      RTCHitN_primID(args->hit, args->N, i) / context->segmentsPerStrand == context->ignoredStrand)
    {
      args->valid[i] = 0;
    }
  }
}

/// Embree's last error, in words.
std::string embreeError(RTCDevice device)
{
  switch (rtcGetDeviceError(device))
  {
    case RTC_ERROR_NONE:
      return "no error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
    default:
      return "unknown error";
  }
}

float maxComponent(const glm::vec3& v)
{
  return std::max(v.x, std::max(v.y, v.z));
}

/// A basis around unit @p n: two unit vectors perpendicular to it and to each other.
void basisAround(const glm::vec3& n, glm::vec3& a, glm::vec3& b)
{
  const float sign = std::copysign(1.0f, n.z);
  const float k = -1.0f / (sign + n.z);
  const float m = n.x * n.y * k;
  a = glm::vec3(1.0f + sign * n.x * n.x * k, sign * m, -sign * n.x);
  b = glm::vec3(m, sign + n.y * n.y * k, -n.y);
}

/// The scene: Embree's geometry and what shading needs beside it.
class Scene
{
public:
  Scene(const TriangleMesh& surface,
    const Groom& groom,
    const PinholeCamera& camera,
    const PathTraceLights& lights,
    const PathTraceOptions& options);

  RTCScene embree() const { return scene_.get(); }
  unsigned curvesId() const { return curvesId_; }
  unsigned skinId() const { return skinId_; }
  unsigned segmentsPerStrand() const { return segmentsPerStrand_; }
  unsigned nodesPerStrand() const { return segmentsPerStrand_ + 1; }
  const std::vector<glm::vec4>& nodes() const { return nodes_; }
  const std::vector<glm::vec3>& strandColours() const { return colours_; }
  const TriangleMesh& surface() const { return surface_; }
  const std::vector<glm::vec3>& skinNormals() const { return skinNormals_; }
  float radius() const { return radius_; }
  glm::vec3 centre() const { return centre_; }

private:
  std::unique_ptr<RTCDeviceTy, DeviceDeleter> device_;
  std::unique_ptr<RTCSceneTy, SceneDeleter> scene_;
  unsigned curvesId_ = RTC_INVALID_GEOMETRY_ID;
  unsigned skinId_ = RTC_INVALID_GEOMETRY_ID;
  unsigned segmentsPerStrand_ = 1;
  std::vector<glm::vec4> nodes_; ///< x, y, z, radius; Embree reads it in place
  std::vector<unsigned> segments_;
  std::vector<unsigned char> segmentFlags_;
  std::vector<glm::vec3> colours_;
  const TriangleMesh& surface_;
  std::vector<glm::vec3> skinNormals_;
  float radius_ = 1.0f;
  glm::vec3 centre_{ 0.0f };
};

Scene::Scene(const TriangleMesh& surface,
  const Groom& groom,
  const PinholeCamera& camera,
  const PathTraceLights& lights,
  const PathTraceOptions& options)
  : surface_(surface)
{
  (void)lights;
  const std::string config =
    options.threads > 0 ? "threads=" + std::to_string(options.threads) : std::string();
  device_.reset(rtcNewDevice(config.empty() ? nullptr : config.c_str()));
  if (!device_)
  {
    throw Error("path tracer: Embree could not start (" + embreeError(nullptr) + ")");
  }
  scene_.reset(rtcNewScene(device_.get()));
  rtcSetSceneFlags(scene_.get(), RTC_SCENE_FLAG_ROBUST);

  // The scene's bounds: the lights and the default width are scaled by them.
  glm::vec3 low(std::numeric_limits<float>::max());
  glm::vec3 high(-std::numeric_limits<float>::max());
  const auto grow = [&](const glm::vec3& p)
  {
    low = glm::min(low, p);
    high = glm::max(high, p);
  };
  if (options.showSurface)
  {
    for (const glm::vec3& p : surface.positions)
    {
      grow(p);
    }
  }
  for (const StrandTile& tile : groom.tiles())
  {
    for (const glm::vec3& p : tile.nodes)
    {
      grow(p);
    }
  }
  if (low.x > high.x)
  {
    low = glm::vec3(-1.0f);
    high = glm::vec3(1.0f);
  }
  centre_ = 0.5f * (low + high);
  radius_ = std::max(0.5f * glm::length(high - low), 1e-6f);

  // Strands: round linear curves, one segment per pair of nodes, with their neighbours flagged
  // so that Embree draws no caps inside a strand.
  const int nodesPerStrand = groom.nodesPerStrand();
  const std::size_t strands = groom.strandCount();
  if (strands > 0 && nodesPerStrand >= 2)
  {
    segmentsPerStrand_ = static_cast<unsigned>(nodesPerStrand - 1);
    const float focalDistance = glm::length(camera.focalPoint - camera.position);
    const float pixel = 2.0f * focalDistance *
      std::tan(0.5f * camera.viewAngleDegrees * kPi / 180.0f) /
      static_cast<float>(std::max(options.height, 1));
    const float rootWidth =
      options.strandWidth > 0.0f ? options.strandWidth : options.lineWidthPixels * pixel;
    const std::size_t nodeCount = strands * static_cast<std::size_t>(nodesPerStrand);
    if (!options.nodeWidths.empty() && options.nodeWidths.size() != nodeCount)
    {
      throw Error("path tracer: " + std::to_string(options.nodeWidths.size()) +
        " node widths given for " + std::to_string(nodeCount) + " nodes");
    }
    nodes_.reserve(nodeCount + 1);
    colours_.reserve(strands);
    for (const StrandTile& tile : groom.tiles())
    {
      for (std::size_t s = 0; s < tile.strandCount(); ++s)
      {
        for (int k = 0; k < nodesPerStrand; ++k)
        {
          const glm::vec3& p = tile.nodes[s * static_cast<std::size_t>(nodesPerStrand) + k];
          const float t = static_cast<float>(k) / static_cast<float>(nodesPerStrand - 1);
          const float width = options.nodeWidths.empty() ? rootWidth * strandTaper(t)
                                                         : options.nodeWidths[nodes_.size()];
          nodes_.emplace_back(p, 0.5f * width);
        }
        colours_.push_back(tile.colours[s]);
      }
    }
    segments_.reserve(strands * segmentsPerStrand_ + 1);
    segmentFlags_.reserve(strands * segmentsPerStrand_ + 16);
    for (std::size_t s = 0; s < strands; ++s)
    {
      for (unsigned k = 0; k < segmentsPerStrand_; ++k)
      {
        segments_.push_back(static_cast<unsigned>(s * nodesPerStrand + k));
        unsigned char flags = 0;
        if (k > 0)
        {
          flags |= RTC_CURVE_FLAG_NEIGHBOR_LEFT;
        }
        if (k + 1 < segmentsPerStrand_)
        {
          flags |= RTC_CURVE_FLAG_NEIGHBOR_RIGHT;
        }
        segmentFlags_.push_back(flags);
      }
    }
    const std::size_t segmentCount = segments_.size();
    // Embree reads buffers with 16-byte loads: pad their ends.
    nodes_.emplace_back(0.0f);
    segments_.push_back(0);
    segmentFlags_.resize(segmentFlags_.size() + 16, 0);

    RTCGeometry curves = rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
    rtcSetSharedGeometryBuffer(curves,
      RTC_BUFFER_TYPE_VERTEX,
      0,
      RTC_FORMAT_FLOAT4,
      nodes_.data(),
      0,
      sizeof(glm::vec4),
      nodeCount);
    rtcSetSharedGeometryBuffer(curves,
      RTC_BUFFER_TYPE_INDEX,
      0,
      RTC_FORMAT_UINT,
      segments_.data(),
      0,
      sizeof(unsigned),
      segmentCount);
    rtcSetSharedGeometryBuffer(curves,
      RTC_BUFFER_TYPE_FLAGS,
      0,
      RTC_FORMAT_UCHAR,
      segmentFlags_.data(),
      0,
      sizeof(unsigned char),
      segmentCount);
    rtcSetGeometryIntersectFilterFunction(curves, ignoreOwnStrand);
    rtcSetGeometryOccludedFilterFunction(curves, ignoreOwnStrand);
    rtcCommitGeometry(curves);
    curvesId_ = rtcAttachGeometry(scene_.get(), curves);
    rtcReleaseGeometry(curves);
  }

  if (options.showSurface && !surface.faces.empty())
  {
    RTCGeometry skin = rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(skin,
      RTC_BUFFER_TYPE_VERTEX,
      0,
      RTC_FORMAT_FLOAT3,
      3 * sizeof(float),
      surface.positions.size()));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(skin,
      RTC_BUFFER_TYPE_INDEX,
      0,
      RTC_FORMAT_UINT3,
      3 * sizeof(unsigned),
      surface.faces.size()));
    if (vertices == nullptr || indices == nullptr)
    {
      throw Error(
        "path tracer: Embree could not allocate the surface (" + embreeError(device_.get()) + ")");
    }
    for (std::size_t i = 0; i < surface.positions.size(); ++i)
    {
      std::copy_n(&surface.positions[i].x, 3, vertices + 3 * i);
    }
    for (std::size_t f = 0; f < surface.faces.size(); ++f)
    {
      std::copy_n(surface.faces[f].data(), 3, indices + 3 * f);
    }
    rtcCommitGeometry(skin);
    skinId_ = rtcAttachGeometry(scene_.get(), skin);
    rtcReleaseGeometry(skin);
    skinNormals_ = surface.hasNormals() ? surface.normals : computeVertexNormals(surface);
  }

  rtcCommitScene(scene_.get());
  if (rtcGetDeviceError(device_.get()) != RTC_ERROR_NONE)
  {
    throw Error("path tracer: Embree could not build the scene (" + embreeError(device_.get()) +
      "): " + std::to_string(strands) + " strands, " + std::to_string(surface.faces.size()) +
      " triangles");
  }
}

/// The square key light.
struct AreaLight
{
  glm::vec3 centre{ 0.0f };
  glm::vec3 normal{ 0.0f, 0.0f, 1.0f }; ///< unit, the side that emits (towards the scene)
  glm::vec3 edgeU{ 1.0f, 0.0f, 0.0f };  ///< unit
  glm::vec3 edgeV{ 0.0f, 1.0f, 0.0f };  ///< unit
  float side = 1.0f;
  glm::vec3 radiance{ 1.0f };

  float area() const { return side * side; }

  /// Distance along the unit @p direction from @p origin to the light's emitting face, or
  /// infinity.
  float hit(const glm::vec3& origin, const glm::vec3& direction) const
  {
    if (!(side > 0.0f))
    {
      return std::numeric_limits<float>::infinity(); // switched off: not there at all
    }
    const float denominator = glm::dot(direction, normal);
    if (!(denominator < 0.0f))
    {
      return std::numeric_limits<float>::infinity();
    }
    const float t = glm::dot(centre - origin, normal) / denominator;
    if (!(t > 0.0f))
    {
      return std::numeric_limits<float>::infinity();
    }
    const glm::vec3 local = origin + t * direction - centre;
    const float half = 0.5f * side;
    return std::abs(glm::dot(local, edgeU)) <= half && std::abs(glm::dot(local, edgeV)) <= half
      ? t
      : std::numeric_limits<float>::infinity();
  }

  /// The solid-angle density of reaching the light at distance @p t along @p direction by
  /// sampling its area uniformly.
  float solidAnglePdf(const glm::vec3& direction, float t) const
  {
    const float cosine = -glm::dot(direction, normal);
    return cosine > 0.0f ? t * t / (area() * cosine) : 0.0f;
  }
};

AreaLight makeKeyLight(const Scene& scene, const PathTraceLights& lights)
{
  AreaLight light;
  const glm::vec3 direction = glm::normalize(lights.keyDirection);
  const float distance = 4.0f * scene.radius();
  light.centre = scene.centre() + distance * direction;
  light.normal = -direction;
  basisAround(light.normal, light.edgeU, light.edgeV);
  light.side = lights.keyIntensity > 0.0f ? std::max(lights.keySize, 1e-3f) * scene.radius() : 0.0f;
  // Irradiance π × intensity at the centre: L A / d² = π k.
  light.radiance = light.side > 0.0f
    ? glm::vec3(kPi * lights.keyIntensity * distance * distance / light.area())
    : glm::vec3(0.0f);
  return light;
}

/// Power heuristic of two strategies' densities.
float powerHeuristic(float a, float b)
{
  const float a2 = a * a;
  const float b2 = b * b;
  return a2 + b2 > 0.0f ? a2 / (a2 + b2) : 0.0f;
}

/// What scatters light at a hit: a fibre or the skin.
struct Shading
{
  bool hair = false;
  glm::vec3 position{ 0.0f };
  unsigned strand = kNoStrand;
  // Hair
  HairFrame frame;
  FibreParameters fibre;
  // Skin
  glm::vec3 normal{ 0.0f };    ///< shading normal, on wo's side
  glm::vec3 geometric{ 0.0f }; ///< geometric normal, on wo's side
  glm::vec3 albedo{ 0.0f };
};

class Integrator
{
public:
  Integrator(const Scene& scene,
    const AreaLight& light,
    const PathTraceLights& lights,
    const PathTraceOptions& options)
    : scene_(scene)
    , light_(light)
    , lights_(lights)
    , options_(options)
    , skinAlbedo_(linearFromSrgb(options.skinColour))
    , background_(linearFromSrgb(options.background))
    , epsilon_(1e-4f * scene.radius())
  {
  }

  /// Radiance along the camera ray (@p origin, @p direction).
  glm::vec3 radiance(glm::vec3 origin, glm::vec3 direction, KeyedRandom& random)
  {
    glm::vec3 result(0.0f);
    glm::vec3 throughput(1.0f);
    float previousPdf = 0.0f; // of the BSDF sample that made this ray
    unsigned ignored = kNoStrand;
    for (int depth = 0;; ++depth)
    {
      const float lightT = light_.hit(origin, direction);
      RTCRayHit hit = trace(origin, direction, lightT, ignored);
      if (depth == 0)
      {
        ++cameraRays;
      }
      else
      {
        ++extensionRays;
      }
      if (hit.hit.geomID == RTC_INVALID_GEOMETRY_ID)
      {
        if (lightT < std::numeric_limits<float>::infinity())
        {
          const float weight = depth == 0
            ? 1.0f
            : powerHeuristic(previousPdf, light_.solidAnglePdf(direction, lightT));
          result += clamped(throughput * light_.radiance * weight, depth >= 2);
        }
        else
        {
          result +=
            clamped(throughput * (depth == 0 ? background_ : environment(direction)), depth >= 2);
        }
        break;
      }
      if (depth >= options_.maxDepth)
      {
        break;
      }
      const glm::vec3 wo = -direction;
      const Shading shading = shade(hit, origin, direction);

      // Next-event estimation of the key light.
      result += clamped(throughput * directLight(shading, wo, random), depth >= 1);

      // The next direction, by the BSDF.
      glm::vec3 wi;
      glm::vec3 weight;
      float pdf = 0.0f;
      if (!sampleBsdf(shading, wo, random, wi, weight, pdf))
      {
        break;
      }
      throughput *= weight;
      previousPdf = pdf;
      if (depth >= 3)
      {
        const float survive = std::min(1.0f, maxComponent(throughput));
        if (random.uniform() >= survive)
        {
          break;
        }
        throughput /= survive;
      }
      origin = spawnOrigin(shading, wi);
      direction = wi;
      ignored = shading.strand;
    }
    return result;
  }

  std::uint64_t cameraRays = 0;
  std::uint64_t extensionRays = 0;
  std::uint64_t shadowRays = 0;

private:
  /// @p c, scaled down to options.indirectClamp when it came by more than one scattering.
  glm::vec3 clamped(const glm::vec3& c, bool indirect) const
  {
    const float limit = options_.indirectClamp;
    const float largest = maxComponent(c);
    return indirect && limit > 0.0f && largest > limit ? c * (limit / largest) : c;
  }

  RTCRayHit trace(const glm::vec3& origin,
    const glm::vec3& direction,
    float tfar,
    unsigned ignored) const
  {
    RayContext context;
    rtcInitIntersectContext(&context.embree);
    context.ignoredStrand = ignored;
    context.segmentsPerStrand = scene_.segmentsPerStrand();
    RTCRayHit hit{};
    hit.ray.org_x = origin.x;
    hit.ray.org_y = origin.y;
    hit.ray.org_z = origin.z;
    hit.ray.dir_x = direction.x;
    hit.ray.dir_y = direction.y;
    hit.ray.dir_z = direction.z;
    hit.ray.tnear = 0.0f;
    hit.ray.tfar = tfar;
    hit.ray.mask = 0xffffffffu;
    hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    hit.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_.embree(), &context.embree, &hit);
    return hit;
  }

  bool occluded(const glm::vec3& origin, const glm::vec3& direction, float tfar, unsigned ignored)
  {
    ++shadowRays;
    RayContext context;
    rtcInitIntersectContext(&context.embree);
    context.ignoredStrand = ignored;
    context.segmentsPerStrand = scene_.segmentsPerStrand();
    RTCRay ray{};
    ray.org_x = origin.x;
    ray.org_y = origin.y;
    ray.org_z = origin.z;
    ray.dir_x = direction.x;
    ray.dir_y = direction.y;
    ray.dir_z = direction.z;
    ray.tnear = 0.0f;
    ray.tfar = tfar;
    ray.mask = 0xffffffffu;
    rtcOccluded1(scene_.embree(), &context.embree, &ray);
    return ray.tfar < 0.0f; // Embree sets tfar to −∞ when something is in the way
  }

  glm::vec3 environment(const glm::vec3& direction) const
  {
    const float height = 0.5f + 0.5f * glm::dot(direction, lights_.up);
    return lights_.environmentBelow +
      (lights_.environmentAbove - lights_.environmentBelow) * height;
  }

  Shading shade(const RTCRayHit& hit, const glm::vec3& origin, const glm::vec3& direction) const
  {
    Shading s;
    s.position = origin + hit.ray.tfar * direction;
    const glm::vec3 wo = -direction;
    if (hit.hit.geomID == scene_.curvesId())
    {
      s.hair = true;
      const unsigned segment = hit.hit.primID;
      s.strand = segment / scene_.segmentsPerStrand();
      const unsigned k = segment % scene_.segmentsPerStrand();
      const std::size_t a = static_cast<std::size_t>(s.strand) * scene_.nodesPerStrand() + k;
      const glm::vec3 p0(scene_.nodes()[a]);
      const glm::vec3 p1(scene_.nodes()[a + 1]);
      glm::vec3 tangent = p1 - p0;
      const float length = glm::length(tangent);
      tangent = length > 0.0f ? tangent / length : glm::vec3(1.0f, 0.0f, 0.0f);
      const float u = std::clamp(hit.hit.u, 0.0f, 1.0f);
      const glm::vec3 axis = p0 + u * (p1 - p0);
      glm::vec3 normal = s.position - axis;
      if (!(glm::dot(normal, normal) > 0.0f))
      {
        normal = glm::vec3(hit.hit.Ng_x, hit.hit.Ng_y, hit.hit.Ng_z);
      }
      normal = glm::normalize(normal);
      s.frame = HairFrame::at(tangent, normal, wo);
      const float t = (static_cast<float>(k) + u) / static_cast<float>(scene_.segmentsPerStrand());
      s.fibre = fibreFor(options_.appearance, scene_.strandColours()[s.strand], t);
      return s;
    }
    // Skin: the interpolated vertex normal, both normals turned to wo's side.
    const auto& face = scene_.surface().faces[hit.hit.primID];
    const std::vector<glm::vec3>& normals = scene_.skinNormals();
    const float u = hit.hit.u;
    const float v = hit.hit.v;
    glm::vec3 geometric =
      glm::normalize(glm::vec3(hit.hit.Ng_x, hit.hit.Ng_y, hit.hit.Ng_z) + glm::vec3(1e-30f));
    glm::vec3 normal =
      (1.0f - u - v) * normals[face[0]] + u * normals[face[1]] + v * normals[face[2]];
    normal = glm::dot(normal, normal) > 0.0f ? glm::normalize(normal) : geometric;
    if (glm::dot(geometric, wo) < 0.0f)
    {
      geometric = -geometric;
    }
    if (glm::dot(normal, geometric) < 0.0f)
    {
      normal = -normal;
    }
    s.normal = normal;
    s.geometric = geometric;
    s.albedo = skinAlbedo_;
    return s;
  }

  /// S(wo, wi) and its sampling density.
  glm::vec3 evaluate(const Shading& s, const glm::vec3& wo, const glm::vec3& wi, float& pdf) const
  {
    if (s.hair)
    {
      const HairBsdf bsdf(s.fibre, s.frame.h);
      return bsdf.evaluate(s.frame.toLocal(wo), s.frame.toLocal(wi), pdf);
    }
    const float cosine = glm::dot(s.normal, wi);
    if (!(cosine > 0.0f) || !(glm::dot(s.geometric, wi) > 0.0f))
    {
      pdf = 0.0f;
      return glm::vec3(0.0f);
    }
    pdf = cosine / kPi;
    return s.albedo * (cosine / kPi);
  }

  glm::vec3 directLight(const Shading& s, const glm::vec3& wo, KeyedRandom& random)
  {
    const float u1 = random.uniform();
    const float u2 = random.uniform();
    if (!(light_.side > 0.0f))
    {
      return glm::vec3(0.0f);
    }
    const glm::vec3 point = light_.centre + (u1 - 0.5f) * light_.side * light_.edgeU +
      (u2 - 0.5f) * light_.side * light_.edgeV;
    const glm::vec3 origin = spawnOrigin(s, point - s.position);
    glm::vec3 toLight = point - origin;
    const float distance = glm::length(toLight);
    if (!(distance > 0.0f))
    {
      return glm::vec3(0.0f);
    }
    toLight /= distance;
    const float lightPdf = light_.solidAnglePdf(toLight, distance);
    if (!(lightPdf > 0.0f))
    {
      return glm::vec3(0.0f);
    }
    glm::vec3 weighted(0.0f); // Σ f w over the offsets evaluated, / their count
    if (s.hair)
    {
      // A fibre thinner than a pixel is hit at an offset h uniform across it, and the
      // far-field model shades by h alone: so average the light over stratified offsets
      // rather than take the one this ray hit. Each keeps its own MIS weight against BSDF
      // sampling at that offset. Unbiased, and it smooths the narrow azimuthal lobes.
      const int count = std::max(1, options_.hairOffsetSamples);
      const float jitter = random.uniform();
      const glm::vec3 localO = s.frame.toLocal(wo);
      const glm::vec3 localI = s.frame.toLocal(toLight);
      const HairBsdf fibre(s.fibre, 0.0f);
      for (int j = 0; j < count; ++j)
      {
        const float h = -1.0f + 2.0f * (static_cast<float>(j) + jitter) / static_cast<float>(count);
        float bsdfPdf = 0.0f;
        const glm::vec3 f = fibre.atOffset(h).evaluate(localO, localI, bsdfPdf);
        weighted += f * powerHeuristic(lightPdf, bsdfPdf);
      }
      weighted /= static_cast<float>(count);
    }
    else
    {
      float bsdfPdf = 0.0f;
      weighted = evaluate(s, wo, toLight, bsdfPdf) * powerHeuristic(lightPdf, bsdfPdf);
    }
    if (!(maxComponent(weighted) > 0.0f))
    {
      return glm::vec3(0.0f);
    }
    if (occluded(origin, toLight, distance * (1.0f - 1e-4f), s.strand))
    {
      return glm::vec3(0.0f);
    }
    return weighted * light_.radiance / lightPdf;
  }

  bool sampleBsdf(const Shading& s,
    const glm::vec3& wo,
    KeyedRandom& random,
    glm::vec3& wi,
    glm::vec3& weight,
    float& pdf) const
  {
    const float uLobe = random.uniform();
    const glm::vec2 u(random.uniform(), random.uniform());
    if (s.hair)
    {
      const HairBsdf bsdf(s.fibre, s.frame.h);
      const HairBsdfSample sample = bsdf.sample(s.frame.toLocal(wo), uLobe, u);
      if (!(sample.pdf > 0.0f))
      {
        return false;
      }
      wi = glm::normalize(s.frame.toWorld(sample.wi));
      weight = sample.value / sample.pdf;
      pdf = sample.pdf;
      return maxComponent(weight) > 0.0f;
    }
    // Cosine-weighted about the shading normal.
    const float r = std::sqrt(u.x);
    const float phi = 2.0f * kPi * u.y;
    glm::vec3 a;
    glm::vec3 b;
    basisAround(s.normal, a, b);
    wi = r * std::cos(phi) * a + r * std::sin(phi) * b +
      std::sqrt(std::max(0.0f, 1.0f - u.x)) * s.normal;
    const float cosine = glm::dot(wi, s.normal);
    if (!(cosine > 0.0f) || !(glm::dot(wi, s.geometric) > 0.0f))
    {
      return false;
    }
    pdf = cosine / kPi;
    weight = s.albedo;
    (void)uLobe;
    return true;
  }

  glm::vec3 spawnOrigin(const Shading& s, const glm::vec3& direction) const
  {
    if (s.hair)
    {
      return s.position; // its own strand is ignored by the next ray
    }
    const float side = glm::dot(direction, s.geometric) >= 0.0f ? 1.0f : -1.0f;
    return s.position + side * epsilon_ * s.geometric;
  }

  const Scene& scene_;
  const AreaLight& light_;
  const PathTraceLights& lights_;
  const PathTraceOptions& options_;
  glm::vec3 skinAlbedo_;
  glm::vec3 background_;
  float epsilon_;
};

void checkOptions(const PathTraceOptions& o)
{
  if (o.width <= 0 || o.height <= 0 || o.width > 16384 || o.height > 16384)
  {
    throw Error("path tracer: image size must be in [1, 16384], got " + std::to_string(o.width) +
      " × " + std::to_string(o.height));
  }
  if (o.samplesPerPixel < 1 || o.samplesPerPixel > 1 << 16)
  {
    throw Error("path tracer: samples per pixel must be in [1, 65536], got " +
      std::to_string(o.samplesPerPixel));
  }
  if (!(o.indirectClamp >= 0.0f))
  {
    throw Error("path tracer: the indirect clamp must be 0 (off) or positive");
  }
  if (o.maxDepth < 0 || o.maxDepth > 1024)
  {
    throw Error(
      "path tracer: the most bounces must be in [0, 1024], got " + std::to_string(o.maxDepth));
  }
  if (!(o.strandWidth >= 0.0f) || !std::isfinite(o.strandWidth) || !(o.lineWidthPixels > 0.0f))
  {
    throw Error("path tracer: strand width must be 0 or positive and the line width positive");
  }
  for (const float w : o.nodeWidths)
  {
    if (!(w >= 0.0f) || !std::isfinite(w))
    {
      throw Error("path tracer: node widths must be finite and not negative");
    }
  }
}
} // namespace

glm::vec3 keyLightDirection(const PinholeCamera& camera,
  double azimuthDegrees,
  double elevationDegrees)
{
  const glm::vec3 forward = glm::normalize(camera.focalPoint - camera.position);
  const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::vec3 up = glm::cross(right, forward);
  const double azimuth = azimuthDegrees * std::numbers::pi / 180.0;
  const double elevation = elevationDegrees * std::numbers::pi / 180.0;
  const auto x = static_cast<float>(std::sin(azimuth) * std::cos(elevation));
  const auto y = static_cast<float>(std::sin(elevation));
  const auto z = static_cast<float>(std::cos(azimuth) * std::cos(elevation));
  return glm::normalize(x * right + y * up - z * forward);
}

Image pathTrace(const TriangleMesh& surface,
  const Groom& groom,
  const PinholeCamera& camera,
  const PathTraceLights& lights,
  const PathTraceOptions& options,
  PathTraceStatistics* statistics)
{
  checkOptions(options);
  const auto buildStart = std::chrono::steady_clock::now();
  const Scene scene(surface, groom, camera, lights, options);
  const AreaLight light = makeKeyLight(scene, lights);
  const auto renderStart = std::chrono::steady_clock::now();

  const int width = options.width;
  const int height = options.height;
  const glm::vec3 forward = glm::normalize(camera.focalPoint - camera.position);
  const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::vec3 up = glm::cross(right, forward);
  const float tanHalf = std::tan(0.5f * camera.viewAngleDegrees * kPi / 180.0f);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);

  Image image(width, height, 3, 0.0f);
  const int tilesX = (width + kTile - 1) / kTile;
  const int tilesY = (height + kTile - 1) / kTile;
  const auto tileCount = static_cast<std::size_t>(tilesX) * static_cast<std::size_t>(tilesY);
  std::atomic<std::uint64_t> cameraRays{ 0 };
  std::atomic<std::uint64_t> extensionRays{ 0 };
  std::atomic<std::uint64_t> shadowRays{ 0 };
  std::atomic<std::size_t> tilesDone{ 0 };
  std::mutex progressMutex;
  int reportedPercent = 0;

  parallelFor(tileCount,
    options.threads,
    [&](std::size_t tileIndex)
    {
      Integrator integrator(scene, light, lights, options);
      const int x0 = static_cast<int>(tileIndex % static_cast<std::size_t>(tilesX)) * kTile;
      const int y0 = static_cast<int>(tileIndex / static_cast<std::size_t>(tilesX)) * kTile;
      for (int y = y0; y < std::min(y0 + kTile, height); ++y)
      {
        for (int x = x0; x < std::min(x0 + kTile, width); ++x)
        {
          const auto pixel = static_cast<std::uint64_t>(y) * static_cast<std::uint64_t>(width) +
            static_cast<std::uint64_t>(x);
          glm::dvec3 sum(0.0);
          for (int sample = 0; sample < options.samplesPerPixel; ++sample)
          {
            KeyedRandom random(
              hashKey(hashKey(options.seed, pixel), static_cast<std::uint64_t>(sample)));
            const float sx = (static_cast<float>(x) + random.uniform()) / static_cast<float>(width);
            const float sy =
              (static_cast<float>(y) + random.uniform()) / static_cast<float>(height);
            const glm::vec3 direction = glm::normalize(forward +
              (2.0f * sx - 1.0f) * tanHalf * aspect * right + (2.0f * sy - 1.0f) * tanHalf * up);
            glm::vec3 value = integrator.radiance(camera.position, direction, random);
            // A stray NaN from a degenerate hit must not blacken a pixel.
            for (int c = 0; c < 3; ++c)
            {
              value[c] = std::isfinite(value[c]) ? value[c] : 0.0f;
            }
            sum += glm::dvec3(value);
          }
          const glm::vec3 mean(sum / static_cast<double>(options.samplesPerPixel));
          const glm::vec3 display = srgbFromLinear(mean);
          for (int c = 0; c < 3; ++c)
          {
            image.at(x, y, c) = display[c];
          }
        }
      }
      cameraRays += integrator.cameraRays;
      extensionRays += integrator.extensionRays;
      shadowRays += integrator.shadowRays;
      const std::size_t done = ++tilesDone;
      if (options.progress)
      {
        const int percent = static_cast<int>(100 * done / tileCount);
        const std::lock_guard<std::mutex> lock(progressMutex);
        if (percent > reportedPercent)
        {
          reportedPercent = percent;
          options.progress(static_cast<double>(done) / static_cast<double>(tileCount));
        }
      }
    });

  if (statistics != nullptr)
  {
    const auto end = std::chrono::steady_clock::now();
    statistics->cameraRays = cameraRays;
    statistics->extensionRays = extensionRays;
    statistics->shadowRays = shadowRays;
    statistics->buildSeconds = std::chrono::duration<double>(renderStart - buildStart).count();
    statistics->renderSeconds = std::chrono::duration<double>(end - renderStart).count();
  }
  return image;
}
} // namespace hair
