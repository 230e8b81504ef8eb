// Makes Follicle's example styles: `follicle-make-styles HEAD.off OUTPUT_DIR [BUNNY.off]`.
//
// Head styles: for every texel the program finds the surface point under it on the prepared head
// (a ray from the mapping's axis or centre, outwards, outermost hit), evaluates the style's region
// there, and writes the texel. Parametric styles (sphere-hair, ellipsoid-long-hair, cylinder-fur,
// torus-fur; grown with `follicle-cli grow --surface NAME`) are painted straight in the surface's
// own (u, v) at its head-sized defaults (hair/ParametricSurface.h). With BUNNY.off (the Stanford
// bunny, bunny00.off) it also paints bunny-fur the head's way, cylindrically about +Y, and
// bunny-atlas-fur, the same fur even over the bunny's atlas.
// The output is deterministic: the same inputs give the same files, byte for byte.
// Head frame (libcgal-demo's head.off): Y up, the face towards -X, eyes at y ≈ 12.65,
// z ≈ ±2.0, chin at y ≈ 6, nose tip at (-7.3, 10.9, 0).
#include "hair/core/Error.h"
#include "hair/core/Rng.h"
#include "hair/io/MeshIO.h"
#include "hair/io/StyleIO.h"
#include "hair/mapping/Mapping.h"
#include "hair/style/Style.h"
#include "hair/surface/MeshPreparation.h"
#include "hair/surface/ParametricSurface.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace
{
struct Hit
{
  glm::vec3 position;
  glm::vec3 normal;
};

/// Outermost intersection of the ray o + t·d (t > 0) with the mesh (Möller–Trumbore).
/// Only the faces in @p candidates are tried.
std::optional<Hit> outermostHit(const hair::TriangleMesh& mesh,
  const std::vector<std::size_t>& candidates,
  const glm::vec3& o,
  const glm::vec3& d)
{
  float best = -1.0f;
  std::size_t bestFace = 0;
  for (const std::size_t f : candidates)
  {
    const glm::vec3 a = mesh.positions[mesh.faces[f][0]];
    const glm::vec3 e1 = mesh.positions[mesh.faces[f][1]] - a;
    const glm::vec3 e2 = mesh.positions[mesh.faces[f][2]] - a;
    const glm::vec3 p = glm::cross(d, e2);
    const float det = glm::dot(e1, p);
    if (std::abs(det) < 1e-12f)
    {
      continue;
    }
    const glm::vec3 s = o - a;
    const float u = glm::dot(s, p) / det;
    if (u < 0.0f || u > 1.0f)
    {
      continue;
    }
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(d, q) / det;
    if (v < 0.0f || u + v > 1.0f)
    {
      continue;
    }
    const float t = glm::dot(e2, q) / det;
    if (t > best)
    {
      best = t;
      bestFace = f;
    }
  }
  if (best <= 0.0f)
  {
    return std::nullopt;
  }
  const auto& face = mesh.faces[bestFace];
  const glm::vec3 n = glm::normalize(glm::cross(mesh.positions[face[1]] - mesh.positions[face[0]],
    mesh.positions[face[2]] - mesh.positions[face[0]]));
  return Hit{ o + best * d, n };
}

float smoothstep(float edge0, float edge1, float x)
{
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

/// Smooth value noise in [0, 1] with features of about 1 / frequency units.
float noise(const glm::vec3& p, float frequency, std::uint64_t seed)
{
  const glm::vec3 q = p * frequency;
  const glm::vec3 cell = glm::floor(q);
  const glm::vec3 f = q - cell;
  const glm::vec3 w = f * f * (3.0f - 2.0f * f);
  float result = 0.0f;
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::ivec3 o(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    const glm::ivec3 c = glm::ivec3(cell) + o;
    const std::uint64_t key =
      hair::hashKey(hair::hashKey(hair::hashKey(seed, static_cast<std::uint64_t>(c.x) + 4096),
                      static_cast<std::uint64_t>(c.y) + 4096),
        static_cast<std::uint64_t>(c.z) + 4096);
    const float value = hair::KeyedRandom(key).uniform();
    const float weight =
      (o.x ? w.x : 1.0f - w.x) * (o.y ? w.y : 1.0f - w.y) * (o.z ? w.z : 1.0f - w.z);
    result += weight * value;
  }
  return result;
}

/// What a region asks of a texel.
struct TexelValue
{
  float density = 0.0f;
  float length = 0.0f;
  float growth = 0.0f;
  glm::vec3 colour{ 0.25f, 0.15f, 0.08f };
  glm::vec3 comb{ 0.0f };
};

using Region = std::function<TexelValue(const Hit&)>;

/// Angle around the vertical axis from the front of the face (-X): 0 at the nose, ±π at the back.
float azimuth(const glm::vec3& p)
{
  return std::atan2(p.z, -p.x + 0.3f);
}

glm::vec3 beardColour(const glm::vec3& p)
{
  const glm::vec3 dark(0.16f, 0.09f, 0.05f);
  const glm::vec3 auburn(0.36f, 0.19f, 0.09f);
  return glm::mix(dark, auburn, noise(p, 0.8f, 7));
}

/// The beard's outline: chin, jaw, cheeks and sideburns (1 inside, 0 outside, soft edges).
float beardOutline(const glm::vec3& p, float a)
{
  // Upper edge: the cheek line, rising from the mouth corners to the sideburns.
  const float top = 8.9f + 2.2f * smoothstep(0.55f, 1.45f, a);
  // The back edge slants: sideburns narrow towards the ear.
  const float back = 1.6f - 0.2f * smoothstep(7.5f, 11.0f, p.y);
  return smoothstep(3.6f, 4.4f, p.y) * (1.0f - smoothstep(top - 0.35f, top + 0.15f, p.y)) *
    (1.0f - smoothstep(back - 0.15f, back, a));
}

/// The lips, left bare by every beard.
float lips(const glm::vec3& p, float a)
{
  return (1.0f - smoothstep(0.28f, 0.42f, a)) * smoothstep(7.75f, 7.95f, p.y) *
    (1.0f - smoothstep(8.75f, 8.95f, p.y)) * smoothstep(-5.6f, -6.0f, p.x);
}

/// The moustache: between the upper lip and the nose.
float moustacheBand(const glm::vec3& p, float a)
{
  return (1.0f - smoothstep(0.42f, 0.58f, a)) * smoothstep(8.8f, 9.0f, p.y) *
    (1.0f - smoothstep(9.75f, 9.95f, p.y)) * smoothstep(-5.2f, -5.8f, p.x);
}

/// Full beard with moustache: chin, jaw, cheeks and sideburns, the lips left bare.
TexelValue fullBeard(const Hit& h)
{
  const glm::vec3 p = h.position;
  const float a = std::abs(azimuth(p));
  TexelValue t;
  const float moustache = moustacheBand(p, a);
  const float beard = beardOutline(p, a) * (1.0f - lips(p, a));
  t.density = std::max(beard, moustache);
  // Longest at the chin, shorter on the cheeks; the moustache is trimmed.
  const float chin = 1.0f - smoothstep(0.2f, 1.0f, a);
  const float beardLength =
    0.3f + 0.45f * chin * (1.0f - smoothstep(5.0f, 8.5f, p.y)) + 0.08f * noise(p, 1.5f, 3);
  t.length = moustache > beard ? 0.35f : beardLength;
  t.colour = beardColour(p);
  // Combed down along the face; the moustache down and out to the sides.
  t.comb = moustache > beard ? glm::vec3(-0.1f, -0.9f, 0.5f * std::copysign(1.0f, p.z))
                             : glm::vec3(-0.3f * chin, -1.6f, 0.0f);
  return t;
}

/// Figure 1: a simple beard from a placement and a colour map only (no comb): an even length,
/// dark at the sideburns and lighter, redder at the chin.
TexelValue simpleBeard(const Hit& h)
{
  const glm::vec3 p = h.position;
  const float a = std::abs(azimuth(p));
  TexelValue t;
  t.density = std::max(beardOutline(p, a) * (1.0f - lips(p, a)), moustacheBand(p, a));
  t.length = 0.2f + 0.14f * (1.0f - smoothstep(0.3f, 1.3f, a)) + 0.05f * noise(p, 1.5f, 19);
  const glm::vec3 dark(0.12f, 0.07f, 0.04f);
  const glm::vec3 ginger(0.55f, 0.27f, 0.10f);
  t.colour =
    glm::mix(ginger, dark, smoothstep(0.3f, 1.3f, a)) * (0.85f + 0.3f * noise(p, 1.2f, 23));
  return t;
}

/// Figure 2: a long beard, combed (side-swept, swirling round the chin) or not.
TexelValue longBeard(const Hit& h, bool combed)
{
  const glm::vec3 p = h.position;
  const float a = std::abs(azimuth(p));
  TexelValue t;
  t.density = std::max(beardOutline(p, a) * (1.0f - lips(p, a)), moustacheBand(p, a));
  const float chin = 1.0f - smoothstep(0.2f, 1.1f, a);
  t.length = 0.45f + 0.25f * chin + 0.06f * noise(p, 1.5f, 29);
  t.colour =
    glm::mix(glm::vec3(0.20f, 0.11f, 0.05f), glm::vec3(0.42f, 0.24f, 0.11f), noise(p, 0.9f, 31));
  if (combed)
  {
    // A swirl about the chin, turning anticlockwise as seen from the front, plus a sweep to the
    // subject's left (+Z, the right of a front view).
    const glm::vec2 d(p.y - 7.0f, p.z);
    const glm::vec2 swirl =
      glm::length(d) > 1e-3f ? glm::normalize(glm::vec2(-d.y, d.x)) : glm::vec2(0.0f);
    t.comb = glm::vec3(-0.2f, 1.3f * swirl.x - 0.4f, 1.3f * swirl.y + 1.4f);
  }
  return t;
}

TexelValue uncombedBeard(const Hit& h)
{
  return longBeard(h, false);
}
TexelValue sweptBeard(const Hit& h)
{
  return longBeard(h, true);
}

/// Goatee: chin and moustache joined at the mouth corners.
TexelValue goatee(const Hit& h)
{
  const glm::vec3 p = h.position;
  const float a = std::abs(azimuth(p));
  TexelValue t = fullBeard(h);
  const float chinPatch = (1.0f - smoothstep(0.45f, 0.6f, a)) *
    (1.0f - smoothstep(9.8f, 10.0f, p.y)) * smoothstep(4.8f, 5.4f, p.y);
  t.density *= chinPatch;
  t.colour = glm::vec3(0.08f, 0.06f, 0.05f) + 0.05f * noise(p, 2.0f, 5);
  return t;
}

/// Moustache only: a full one from the nose to a little below the mouth corners, combed down
/// and out.
TexelValue moustache(const Hit& h)
{
  const glm::vec3 p = h.position;
  const float a = std::abs(azimuth(p));
  TexelValue t;
  // The lower edge drops at the mouth corners (a chevron turning down into short "wings").
  const float lower = 8.85f - 0.9f * smoothstep(0.3f, 0.55f, a);
  const float band = (1.0f - smoothstep(0.55f, 0.66f, a)) *
    smoothstep(lower - 0.1f, lower + 0.1f, p.y) * (1.0f - smoothstep(9.8f, 10.0f, p.y)) *
    smoothstep(-5.0f, -5.6f, p.x);
  t.density = band * (1.0f - lips(p, a) * (1.0f - smoothstep(0.3f, 0.42f, a)));
  t.length = 0.3f + 0.1f * smoothstep(0.2f, 0.55f, a);
  t.colour = glm::vec3(0.22f, 0.12f, 0.06f) + 0.06f * noise(p, 2.0f, 37);
  t.comb = glm::vec3(-0.3f, -1.0f, 0.9f * smoothstep(0.0f, 0.4f, a) * std::copysign(1.0f, p.z));
  return t;
}

/// Mutton chops: bushy sideburns flaring down over the cheeks to the jaw; chin and mouth shaved.
TexelValue muttonChops(const Hit& h)
{
  const glm::vec3 p = h.position;
  const float a = std::abs(azimuth(p));
  TexelValue t;
  const float top = 9.3f + 2.3f * smoothstep(0.7f, 1.4f, a);
  const float back = 1.62f - 0.2f * smoothstep(8.0f, 11.5f, p.y);
  // The front edge curves from the mouth corners down and back to the jaw.
  const float bottom = 6.0f + 0.8f * (1.0f - smoothstep(0.5f, 0.9f, a));
  t.density = smoothstep(0.46f, 0.56f, a) * smoothstep(bottom - 0.3f, bottom + 0.2f, p.y) *
    (1.0f - smoothstep(top - 0.3f, top + 0.1f, p.y)) * (1.0f - smoothstep(back - 0.15f, back, a));
  t.length = 0.32f + 0.06f * noise(p, 1.5f, 41);
  t.colour =
    glm::mix(glm::vec3(0.15f, 0.09f, 0.05f), glm::vec3(0.30f, 0.17f, 0.08f), noise(p, 1.0f, 43));
  t.comb = glm::vec3(-0.5f, -1.4f, 0.0f); // down and a little forward
  return t;
}

/// Chin strap: a narrow band along the jaw line from one sideburn round under the chin to the
/// other.
TexelValue chinStrap(const Hit& h)
{
  const glm::vec3 p = h.position;
  const float a = std::abs(azimuth(p));
  TexelValue t;
  // The jaw line: under the chin at the front, rising to the ear; then the sideburns.
  const float jaw = 5.6f + 2.3f * smoothstep(0.45f, 1.45f, a);
  const float halfWidth = 0.38f + 0.1f * smoothstep(0.8f, 1.4f, a);
  const float strap = 1.0f - smoothstep(halfWidth - 0.15f, halfWidth, std::abs(p.y - jaw));
  const float sideburn = smoothstep(1.36f, 1.42f, a) * smoothstep(jaw - 0.3f, jaw, p.y) *
    (1.0f - smoothstep(10.4f, 10.8f, p.y));
  const float back = 1.0f - smoothstep(1.5f, 1.6f, a);
  t.density = std::max(strap, sideburn) * back;
  t.length = 0.16f + 0.04f * noise(p, 2.0f, 47);
  t.colour = glm::vec3(0.17f, 0.10f, 0.05f) + 0.08f * noise(p, 2.0f, 53);
  t.comb = glm::vec3(0.0f, -1.2f, 0.0f);
  return t;
}

/// Stubble that grows: short at time 0, a growth-rate map makes it a beard over time.
TexelValue growingBeard(const Hit& h)
{
  TexelValue t = fullBeard(h);
  t.growth = t.density > 0.0f
    ? 0.5f + 0.5f * (1.0f - smoothstep(0.2f, 1.2f, std::abs(azimuth(h.position))))
    : 0.0f;
  t.length = t.density > 0.0f ? 0.04f : 0.0f;
  return t;
}

/// Eyebrows: arched bands on the brow ridge just above the eye holes (y 12.3..13.1,
/// |z| 1.15..2.95), thickest at the inner end, combed out towards the temples and slightly up.
TexelValue eyebrows(const Hit& h)
{
  const glm::vec3 p = h.position;
  TexelValue t;
  const float z = std::abs(p.z);
  const float along = (z - 0.85f) / 2.45f; // 0 at the inner end, 1 at the outer end
  if (p.x > -3.0f || along < -0.1f || along > 1.1f)
  {
    return t;
  }
  // The arch peaks two thirds of the way out and drops at the temple.
  const float arch = std::sin(glm::pi<float>() * std::clamp(0.75f * along + 0.1f, 0.0f, 1.0f));
  const float centre = 13.28f + 0.2f * arch - 0.12f * smoothstep(0.7f, 1.0f, along);
  const float halfWidth = 0.24f * (1.0f - 0.45f * along);
  const float band = 1.0f - smoothstep(halfWidth * 0.65f, halfWidth, std::abs(p.y - centre));
  const float ends = smoothstep(-0.05f, 0.05f, along) * (1.0f - smoothstep(0.92f, 1.05f, along));
  t.density = band * ends;
  t.length = 0.32f + 0.12f * (1.0f - along);
  t.colour = glm::vec3(0.09f, 0.06f, 0.04f) + 0.05f * noise(p, 3.0f, 11);
  // Inner hairs point up, outer ones sweep out towards the temple; all lie close to the skin.
  t.comb = glm::vec3(0.4f, 0.7f * (1.0f - along) + 0.1f, std::copysign(1.3f * along + 0.4f, p.z));
  return t;
}

/// Scalp hair: above a hairline high on the forehead, low at the nape. Short at the front and
/// swept back over the crown so nothing hangs over the eyes; longer at the sides and back.
TexelValue scalp(const Hit& h)
{
  const glm::vec3 p = h.position;
  const float a = std::abs(azimuth(p));
  TexelValue t;
  const float front = 15.0f;
  const float temple = 13.4f;
  const float aboveEar = 12.4f;
  const float nape = 6.5f;
  float hairline = a < 1.2f ? glm::mix(front, temple, smoothstep(0.0f, 1.2f, a))
    : a < 1.75f             ? glm::mix(temple, aboveEar, smoothstep(1.2f, 1.75f, a))
                            : glm::mix(aboveEar, nape, smoothstep(1.75f, 2.6f, a));
  t.density = smoothstep(hairline - 0.1f, hairline + 0.3f, p.y);
  // Length grows with the distance from the front hairline: 6 × length is about 1.4 at the
  // forehead (swept back, it stays off the eyes), 3.5 at the crown and 5 at the nape.
  const glm::vec3 hairlineFront(-5.5f, 15.5f, 0.0f);
  const float fromFront = glm::length(p - hairlineFront);
  const float backness = smoothstep(0.3f, 2.4f, a);
  t.length = 0.22f + 0.62f * smoothstep(0.5f, 11.0f, fromFront) + 0.08f * noise(p, 0.7f, 13);
  t.colour =
    glm::mix(glm::vec3(0.10f, 0.06f, 0.035f), glm::vec3(0.30f, 0.17f, 0.08f), noise(p, 0.5f, 17));
  // Along the scalp, away from a point at the front hairline: back over the crown at the front
  // (lifting the fringe off the forehead), back and down at the sides and the back. The field
  // has no parting or whorl on the scalp, so every strand lies on the hair behind it. Combed
  // harder, the strands lie so flat that the scalp shows between their roots at the back of the
  // crown.
  const glm::vec3 away = p - hairlineFront + glm::vec3(0.0f, 0.6f * (1.0f - backness), 0.0f);
  const glm::vec3 along = away - glm::dot(away, h.normal) * h.normal;
  t.comb = 1.3f * (glm::length(along) > 1e-3f ? glm::normalize(along) : glm::vec3(0.0f));
  return t;
}

/// A mohawk: the scalp's hair in a strip along the midline of the crown only, dyed, standing up.
TexelValue mohawk(const Hit& h)
{
  const glm::vec3 p = h.position;
  TexelValue t = scalp(h);
  t.density *= (1.0f - smoothstep(0.9f, 1.4f, std::abs(p.z))) * smoothstep(9.0f, 10.0f, p.y);
  t.length = 0.75f + 0.05f * noise(p, 0.7f, 17);
  t.colour =
    glm::mix(glm::vec3(0.75f, 0.08f, 0.45f), glm::vec3(0.95f, 0.35f, 0.65f), noise(p, 0.9f, 19));
  t.comb = glm::vec3(0.0f, 0.6f, 0.0f);
  return t;
}

/// The surface point under every texel of a size × size map (row-major, v = 0 first): a ray from
/// the mapping's axis (cylindrical) or centre (spherical), outwards, outermost hit.
using TexelHits = std::vector<std::optional<Hit>>;

TexelHits castTexels(const hair::TriangleMesh& mesh,
  const hair::MappingParameters& parameters,
  int size)
{
  const hair::ResolvedMapping mapping = hair::resolveMapping(parameters, mesh);
  TexelHits hits(static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
  std::vector<std::size_t> allFaces(mesh.faces.size());
  for (std::size_t f = 0; f < allFaces.size(); ++f)
  {
    allFaces[f] = f;
  }
  for (int y = 0; y < size; ++y)
  {
    // A cylindrical row's rays all lie in one plane across the axis: only the faces that plane
    // cuts can be hit (the test is conservative, so the hits are those of the full search).
    std::vector<std::size_t> rowFaces;
    if (mapping.kind != hair::MappingKind::Spherical)
    {
      const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(size);
      const float height = glm::dot(mapping.centre, mapping.axis) + mapping.heightMin +
        v * (mapping.heightMax - mapping.heightMin);
      for (std::size_t f = 0; f < mesh.faces.size(); ++f)
      {
        float lo = std::numeric_limits<float>::max();
        float hi = std::numeric_limits<float>::lowest();
        for (int c = 0; c < 3; ++c)
        {
          const float s = glm::dot(mesh.positions[mesh.faces[f][c]], mapping.axis);
          lo = std::min(lo, s);
          hi = std::max(hi, s);
        }
        const float margin = 1e-4f * (1.0f + std::abs(height));
        if (lo - margin <= height && height <= hi + margin)
        {
          rowFaces.push_back(f);
        }
      }
    }
    const std::vector<std::size_t>& candidates =
      mapping.kind == hair::MappingKind::Spherical ? allFaces : rowFaces;
    for (int x = 0; x < size; ++x)
    {
      const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(size);
      const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(size);
      const float theta = (u - 0.5f) * glm::two_pi<float>();
      const glm::vec3 around = std::cos(theta) * mapping.front + std::sin(theta) * mapping.side;
      glm::vec3 origin;
      glm::vec3 direction;
      if (mapping.kind == hair::MappingKind::Spherical)
      {
        const float latitude = (v - 0.5f) * glm::pi<float>();
        origin = mapping.centre;
        direction = std::cos(latitude) * around + std::sin(latitude) * mapping.axis;
      }
      else
      {
        origin = mapping.centre +
          (mapping.heightMin + v * (mapping.heightMax - mapping.heightMin)) * mapping.axis;
        direction = around;
      }
      hits[static_cast<std::size_t>(y) * static_cast<std::size_t>(size) +
        static_cast<std::size_t>(x)] = outermostHit(mesh, candidates, origin, direction);
    }
  }
  return hits;
}

void paint(hair::Style& style, const TexelHits& hits, const Region& region, int size)
{
  style.placement.image = hair::Image(size, size, 3, 0.0f);
  style.colour.image = hair::Image(size, size, 3, 0.0f);
  style.comb.image = hair::Image(size, size, 3, 0.0f);
  const float comb = style.growth.combScale;
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      const std::optional<Hit>& hit =
        hits[static_cast<std::size_t>(y) * static_cast<std::size_t>(size) +
          static_cast<std::size_t>(x)];
      TexelValue t;
      if (hit)
      {
        t = region(*hit);
      }
      style.placement.image.at(x, y, 0) = std::clamp(t.density, 0.0f, 1.0f);
      style.placement.image.at(x, y, 1) = std::clamp(t.length, 0.0f, 1.0f);
      style.placement.image.at(x, y, 2) = std::clamp(t.growth, 0.0f, 1.0f);
      for (int c = 0; c < 3; ++c)
      {
        style.colour.image.at(x, y, c) = std::clamp(t.colour[c], 0.0f, 1.0f);
        // Stored so that comb × comb_scale is the vector the region asked for.
        style.comb.image.at(x, y, c) = std::clamp(t.comb[c] / comb, -1.0f, 1.0f);
      }
    }
  }
}

/// A region painted straight in a parametric surface's (u, v): u around, v along.
using ParametricRegion = std::function<TexelValue(float u, float v, const hair::SurfacePoint&)>;

void paintParametric(hair::Style& style,
  const hair::ParametricSurface& surface,
  const ParametricRegion& region,
  int size)
{
  style.placement.image = hair::Image(size, size, 3, 0.0f);
  style.colour.image = hair::Image(size, size, 3, 0.0f);
  style.comb.image = hair::Image(size, size, 3, 0.0f);
  const float comb = style.growth.combScale;
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(size);
      const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(size);
      const TexelValue t = region(u, v, surface.evaluate(u, v));
      style.placement.image.at(x, y, 0) = std::clamp(t.density, 0.0f, 1.0f);
      style.placement.image.at(x, y, 1) = std::clamp(t.length, 0.0f, 1.0f);
      style.placement.image.at(x, y, 2) = std::clamp(t.growth, 0.0f, 1.0f);
      for (int c = 0; c < 3; ++c)
      {
        style.colour.image.at(x, y, c) = std::clamp(t.colour[c], 0.0f, 1.0f);
        style.comb.image.at(x, y, c) = std::clamp(t.comb[c] / comb, -1.0f, 1.0f);
      }
    }
  }
}

glm::vec3 unit(const glm::vec3& v)
{
  const float n = glm::length(v);
  return n > 1e-6f ? v / n : glm::vec3(0.0f);
}

/// Distance between two u values on the wrapping circle, in [0, 0.5].
float uDistance(float u, float centre)
{
  const float d = std::abs(u - centre);
  return std::min(d, 1.0f - d);
}

/// Sphere (Fig. 5 left): a head of hair on the upper half, the "face" (u = 0.5 faces -X, the
/// front view) left bare; combed down the sphere.
TexelValue sphereHair(float u, float v, const hair::SurfacePoint& s)
{
  TexelValue t;
  const float face =
    (1.0f - smoothstep(0.14f, 0.2f, uDistance(u, 0.5f))) * (1.0f - smoothstep(0.72f, 0.76f, v));
  t.density = smoothstep(0.5f, 0.54f, v) * (1.0f - face);
  t.length = 0.45f + 0.05f * noise(s.position, 0.4f, 61);
  t.colour = glm::mix(
    glm::vec3(0.55f, 0.38f, 0.16f), glm::vec3(0.78f, 0.60f, 0.30f), noise(s.position, 0.35f, 67));
  t.comb = -0.8f * unit(s.dPdv); // towards the south pole
  return t;
}

/// Ellipsoid (Fig. 5 middle): long hair from the crown that drapes over the ellipsoid, kept off
/// it by collision with the exact bounding volume.
TexelValue ellipsoidHair(float u, float v, const hair::SurfacePoint& s)
{
  TexelValue t;
  const float face =
    (1.0f - smoothstep(0.13f, 0.19f, uDistance(u, 0.5f))) * (1.0f - smoothstep(0.8f, 0.84f, v));
  t.density = smoothstep(0.56f, 0.6f, v) * (1.0f - face);
  t.length = 0.9f + 0.1f * noise(s.position, 0.4f, 71);
  t.colour = glm::mix(
    glm::vec3(0.07f, 0.05f, 0.04f), glm::vec3(0.22f, 0.13f, 0.07f), noise(s.position, 0.3f, 73));
  t.comb = -0.6f * unit(s.dPdv);
  return t;
}

/// Cylinder (Fig. 5 right): fur all over with a spiral of colour, combed along the spiral.
TexelValue cylinderFur(float u, float v, const hair::SurfacePoint& s)
{
  TexelValue t;
  t.density = smoothstep(0.02f, 0.05f, v) * (1.0f - smoothstep(0.95f, 0.98f, v));
  t.length = 0.22f + 0.04f * noise(s.position, 0.6f, 79);
  const float stripe = 0.5f + 0.5f * std::sin(glm::two_pi<float>() * (3.0f * u + 2.0f * v));
  t.colour = glm::mix(glm::vec3(0.85f, 0.78f, 0.65f),
    glm::vec3(0.35f, 0.18f, 0.08f),
    smoothstep(0.35f, 0.65f, stripe));
  t.comb = 0.9f * unit(unit(s.dPdu) + 0.8f * unit(s.dPdv));
  return t;
}

/// Torus (Fig. 6 left): short fur all over in rings of colour, combed round the ring.
TexelValue torusFur(float u, float v, const hair::SurfacePoint& s)
{
  TexelValue t;
  t.density = 1.0f;
  t.length = 0.5f + 0.1f * noise(s.position, 0.8f, 83);
  const float ring = 0.5f + 0.5f * std::cos(glm::two_pi<float>() * 8.0f * u);
  t.colour = glm::mix(
    glm::vec3(0.90f, 0.62f, 0.20f), glm::vec3(0.20f, 0.10f, 0.05f), smoothstep(0.3f, 0.7f, ring));
  (void)v;
  t.comb = 0.8f * unit(s.dPdu);
  return t;
}

/// Bunny (Fig. 6 right): fur on the whole body, lighter on the belly, combed towards the tail.
TexelValue bunnyFur(const Hit& h)
{
  const glm::vec3 p = h.position;
  TexelValue t;
  t.density = 1.0f;
  t.length = 0.7f + 0.2f * noise(p, 8.0f, 89);
  const glm::vec3 brown(0.45f, 0.33f, 0.22f);
  const glm::vec3 cream(0.85f, 0.78f, 0.66f);
  t.colour =
    glm::mix(brown, cream, smoothstep(-0.1f, -0.35f, p.y)) * (0.8f + 0.35f * noise(p, 6.0f, 97));
  t.comb = glm::vec3(0.0f);
  return t;
}
} // namespace

int main(int argc, char** argv)
{
  if (argc != 3 && argc != 4)
  {
    std::cerr << "usage: follicle-make-styles HEAD.off OUTPUT_DIR [BUNNY.off]\n";
    return 2;
  }
  try
  {
    const hair::TriangleMesh head = hair::prepareMesh(hair::readOff(argv[1]));
    const std::string out = argv[2];
    const auto defaults = [](hair::Style& style, const std::string& title)
    {
      style.name = title;
      style.mapping.kind = hair::MappingKind::Cylindrical;
      style.growth.segments = 15;
      style.growth.maxLength = 3.0f;
      style.growth.maxDensity = 10.0f;
      style.growth.stiffness = 6.0f;
      style.growth.gravity = 1.0f;
      style.growth.directionJitter = 0.25f;
      style.growth.lengthJitter = 0.15f;
      style.growth.colourJitter = 0.12f;
      style.growth.combScale = 2.0f;
      style.volume.kind = hair::VolumeKind::Fitted;
      style.volume.fitScale = 0.9f;
    };
    const auto save = [&](const hair::Style& style, const std::string& name)
    {
      hair::saveStyle(style, out + "/" + name + "/style.json");
      std::cout << "wrote " << out << "/" << name << "\n";
    };
    TexelHits cylindricalHits;
    TexelHits sphericalHits;
    const auto make = [&](const std::string& name,
                        const std::string& title,
                        const Region& region,
                        const std::function<void(hair::Style&)>& tune)
    {
      hair::Style style = hair::makeEmptyStyle(256);
      defaults(style, title);
      tune(style);
      // Every head style is painted from the same few ray casts, one per mapping kind.
      const bool spherical = style.mapping.kind == hair::MappingKind::Spherical;
      TexelHits& hits = spherical ? sphericalHits : cylindricalHits;
      if (hits.empty())
      {
        hits = castTexels(head, style.mapping, 256);
      }
      paint(style, hits, region, 256);
      save(style, name);
    };
    const auto none = [](hair::Style&) {};
    // The default style shows itself lit, with darker roots.
    make("full-beard",
      "Full beard with moustache",
      fullBeard,
      [](hair::Style& s)
      {
        s.appearance.shading = hair::ShadingModel::KajiyaKay;
        s.appearance.rootToTip = 0.25f;
      });
    make("simple-beard", "Simple beard (placement and colour maps only)", simpleBeard, none);
    make("uncombed-beard", "Long beard, not combed", uncombedBeard, none);
    make(
      "swept-beard", "Long beard, swirled and swept to one side by its comb map", sweptBeard, none);
    make("goatee", "Goatee", goatee, none);
    make("moustache", "Moustache", moustache, [](hair::Style& s) { s.growth.maxDensity = 14.0f; });
    make("mutton-chops", "Mutton chops", muttonChops, none);
    make("chin-strap",
      "Chin strap",
      chinStrap,
      [](hair::Style& s)
      {
        s.growth.maxDensity = 16.0f;
        s.growth.stiffness = 12.0f;
      });
    make("growing-beard",
      "Beard growing over time",
      growingBeard,
      [](hair::Style& s)
      {
        s.growth.maxGrowthRate = 1.0f;
        s.growth.time = 0.0f;
      });
    make("eyebrows",
      "Eyebrows",
      eyebrows,
      [](hair::Style& s)
      {
        s.growth.maxLength = 1.0f;
        s.growth.maxDensity = 24.0f;
        s.growth.stiffness = 20.0f;
        s.growth.directionJitter = 0.15f;
        s.growth.combScale = 2.0f;
      });
    make("scalp",
      "Scalp hair",
      scalp,
      [](hair::Style& s)
      {
        s.mapping.kind = hair::MappingKind::Spherical;
        s.growth.maxLength = 6.0f;
        s.growth.maxDensity = 6.0f;
        s.growth.stiffness = 3.0f;
        s.growth.directionJitter = 0.15f;
        s.volume.fitScale = 0.92f;
      });
    // The same scalp, curly (issue 15's curl map): stiff enough to stand off the head, so that
    // the curls are not pressed flat on it, with a little frizz, lit so that the turns show; in
    // more segments, so that each turn has about ten nodes. Curls a little looser at the front.
    make("curly-scalp",
      "Curly scalp hair (curl map)",
      scalp,
      [](hair::Style& s)
      {
        s.mapping.kind = hair::MappingKind::Spherical;
        s.growth.maxLength = 5.0f;
        s.growth.maxDensity = 1.0f;
        s.growth.segments = 60;
        s.growth.stiffness = 25.0f;
        s.growth.directionJitter = 0.15f;
        s.growth.combScale = 0.3f;
        s.growth.maxCurlRadius = 0.45f;
        s.growth.maxCurlFrequency = 1.1f;
        s.growth.maxFrizz = 0.06f;
        s.appearance.shading = hair::ShadingModel::KajiyaKay;
        s.appearance.rootToTip = 0.2f;
        s.volume.fitScale = 0.92f;
        const int size = 64;
        s.curlMap.image = hair::Image(size, size, 3, 0.0f);
        for (int y = 0; y < size; ++y)
        {
          for (int x = 0; x < size; ++x)
          {
            const float front = 0.5f + 0.5f * std::cos(6.2831853f * static_cast<float>(x) / size);
            s.curlMap.image.at(x, y, 0) = 0.7f + 0.3f * front;
            s.curlMap.image.at(x, y, 1) = 1.0f - 0.3f * front;
            s.curlMap.image.at(x, y, 2) = 0.5f;
          }
        }
      });

    // A beard greying on the growth slider (issue 15's ageing map): the full beard's colours at
    // time 0, the ageing map's greys (salt and pepper: most strands silver, some darker) at
    // growth.ageing_time and after; lengths do not grow, so only the colour changes.
    make("greying-beard",
      "Beard greying over growth time (ageing map)",
      fullBeard,
      [](hair::Style& s)
      {
        s.appearance.shading = hair::ShadingModel::KajiyaKay;
        s.appearance.rootToTip = 0.25f;
        s.growth.ageingTime = 1.0f;
        const int size = 256;
        s.ageingMap.image = hair::Image(size, size, 3, 0.0f);
        for (int y = 0; y < size; ++y)
        {
          for (int x = 0; x < size; ++x)
          {
            // Texel by texel, not in patches: a grey beard is salt and pepper.
            const glm::vec3 at(static_cast<float>(x), static_cast<float>(y), 0.0f);
            const float silver = noise(at, 3.7f, 23) > 0.35f ? 0.68f : 0.26f;
            for (int c = 0; c < 3; ++c)
            {
              s.ageingMap.image.at(x, y, c) = silver + (c == 2 ? 0.03f : 0.0f);
            }
          }
        }
      });
    // A goatee of thick, tapered hairs (issue 15's thickness map): roots wider at the chin than at
    // the sides, tips a tenth of the root; for close-ups with the path tracer, which draws each
    // node's width.
    make("tapered-goatee",
      "Goatee of tapered hairs (thickness map)",
      goatee,
      [](hair::Style& s)
      {
        s.growth.maxDensity = 1.5f;
        s.growth.maxWidth = 0.08f;
        s.growth.stiffness = 12.0f;
        const int size = 64;
        s.thicknessMap.image = hair::Image(size, size, 3, 0.0f);
        for (int y = 0; y < size; ++y)
        {
          for (int x = 0; x < size; ++x)
          {
            const float chin = 0.5f + 0.5f * std::cos(6.2831853f * static_cast<float>(x) / size);
            s.thicknessMap.image.at(x, y, 0) = 0.4f + 0.6f * chin;
            s.thicknessMap.image.at(x, y, 1) = 0.1f;
          }
        }
      });
    // A gel mohawk (issue 15's stiffness map): a strip of long hair along the crown that stands
    // up where the map is stiff, in a style whose own stiffness would let it flop over.
    make("gel-mohawk",
      "Mohawk held up by gel (stiffness map)",
      mohawk,
      [](hair::Style& s)
      {
        s.mapping.kind = hair::MappingKind::Spherical;
        s.growth.maxLength = 6.0f;
        s.growth.maxDensity = 12.0f;
        s.growth.stiffness = 2.0f;
        s.growth.maxStiffness = 400.0f;
        s.growth.directionJitter = 0.1f;
        s.growth.combScale = 1.0f;
        s.appearance.shading = hair::ShadingModel::KajiyaKay;
        s.volume.fitScale = 0.92f;
        s.stiffnessMap.image = hair::Image(32, 32, 3, 1.0f);
      });

    // Parametric surfaces (follicle-cli grow --surface NAME), painted in their own (u, v).
    const auto makeParametric = [&](const std::string& name,
                                  const std::string& title,
                                  const std::string& surfaceName,
                                  const ParametricRegion& region,
                                  const std::function<void(hair::Style&)>& tune)
    {
      const std::unique_ptr<hair::ParametricSurface> surface =
        hair::makeParametricSurface(surfaceName);
      hair::Style style = hair::makeEmptyStyle(256);
      defaults(style, title);
      style.mapping.kind = hair::MappingKind::Parametric;
      tune(style);
      paintParametric(style, *surface, region, 256);
      save(style, name);
    };
    makeParametric("sphere-hair",
      "Hair on a sphere",
      "sphere",
      sphereHair,
      [](hair::Style& s)
      {
        s.growth.maxLength = 8.0f;
        s.growth.maxDensity = 3.0f;
        s.growth.stiffness = 4.0f;
      });
    makeParametric("ellipsoid-long-hair",
      "Long hair draped over an ellipsoid",
      "ellipsoid",
      ellipsoidHair,
      [](hair::Style& s)
      {
        s.growth.maxLength = 14.0f;
        s.growth.maxDensity = 3.0f;
        s.growth.segments = 30;
        s.growth.stiffness = 1.5f;
        s.volume.fitScale = 1.0f; // fitted on a parametric surface: its exact ellipsoid
      });
    makeParametric("cylinder-fur",
      "Fur on a cylinder",
      "cylinder",
      cylinderFur,
      [](hair::Style& s)
      {
        s.growth.maxLength = 6.0f;
        s.growth.maxDensity = 3.0f;
        s.growth.stiffness = 12.0f;
        s.volume.kind = hair::VolumeKind::None;
      });
    makeParametric("torus-fur",
      "Fur on a torus",
      "torus",
      torusFur,
      [](hair::Style& s)
      {
        s.growth.maxLength = 2.0f;
        s.growth.maxDensity = 3.0f;
        s.growth.stiffness = 10.0f;
        s.volume.kind = hair::VolumeKind::None;
      });

    if (argc == 4)
    {
      // The Stanford bunny (about 1 unit across): cylindrical mapping about its vertical axis.
      const hair::TriangleMesh bunny = hair::prepareMesh(hair::readOff(argv[3]));
      hair::Style style = hair::makeEmptyStyle(256);
      defaults(style, "Fur on the Stanford bunny");
      style.growth.maxLength = 0.06f;
      style.growth.maxDensity = 2.0f;
      style.growth.stiffness = 10.0f;
      style.growth.directionJitter = 0.3f;
      style.volume.kind = hair::VolumeKind::None;
      paint(style, castTexels(bunny, style.mapping, 256), bunnyFur, 256);
      save(style, "bunny-fur");

      // The same fur longer and softer, gathered into clumps (issue 15's clump map): strength
      // 0.85 everywhere, clumps of radius 0.025, the pointed locks of wet or matted fur.
      hair::Style clumped = style;
      clumped.name = "Clumped fur on the Stanford bunny";
      clumped.growth.maxLength = 0.1f;
      clumped.growth.stiffness = 4.0f;
      clumped.growth.maxClumpRadius = 0.025f;
      clumped.clumpMap.image = hair::Image(64, 64, 3, 0.0f);
      for (int y = 0; y < 64; ++y)
      {
        for (int x = 0; x < 64; ++x)
        {
          clumped.clumpMap.image.at(x, y, 0) = 217.0f / 255.0f;
          clumped.clumpMap.image.at(x, y, 1) = 1.0f;
        }
      }
      save(clumped, "clumped-bunny-fur");

      // The same fur, uniform, on the bunny's atlas (hair/mapping/Atlas.h): equal texels per
      // unit area, so the paper's per-texel density is even over the ears too. The atlas is
      // made when the style is grown (it is the same every time); its file is not kept here.
      hair::Style even = hair::makeEmptyStyle(256);
      defaults(even, "Even fur on the Stanford bunny's atlas");
      even.mapping.kind = hair::MappingKind::Atlas;
      even.growth.maxLength = 0.06f;
      even.growth.maxDensity = 2.0f;
      even.growth.stiffness = 10.0f;
      even.growth.directionJitter = 0.3f;
      even.volume.kind = hair::VolumeKind::None;
      for (int y = 0; y < 256; ++y)
      {
        for (int x = 0; x < 256; ++x)
        {
          even.placement.image.at(x, y, 0) = 1.0f;
          even.placement.image.at(x, y, 1) = 1.0f;
          const glm::vec3 brown(0.55f, 0.38f, 0.22f);
          for (int c = 0; c < 3; ++c)
          {
            even.colour.image.at(x, y, c) = std::round(brown[c] * 255.0f) / 255.0f;
          }
        }
      }
      save(even, "bunny-atlas-fur");

      // doc/DISTORTION.md's per-area row (follicle-cli distortion --compare, uniformFurDensity):
      // density 1 everywhere under cylindrical mapping, per_area, 100,000 strands over the
      // prepared bunny's area, short fur of 3 segments, every other parameter the empty style's.
      // Its max_density (about 1.6 million per square unit) is why the density has no ceiling.
      hair::Style uniform = hair::makeEmptyStyle(256);
      uniform.name = "Uniform fur per unit area on the Stanford bunny (doc/DISTORTION.md)";
      for (int y = 0; y < 256; ++y)
      {
        for (int x = 0; x < 256; ++x)
        {
          uniform.placement.image.at(x, y, 0) = 1.0f;
          uniform.placement.image.at(x, y, 1) = 1.0f;
        }
      }
      uniform.mapping.kind = hair::MappingKind::Cylindrical;
      uniform.growth.maxLength = 0.01f;
      uniform.growth.segments = 3;
      uniform.growth.densityMode = hair::DensityMode::PerArea;
      uniform.growth.maxDensity = static_cast<float>(100000.0 / hair::surfaceArea(bunny));
      save(uniform, "bunny-per-area");
    }
  }
  catch (const hair::Error& e)
  {
    std::cerr << "follicle-make-styles: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
