// Makes Follicle's example styles: maps painted from regions defined in 3D on the prepared head.
//
// For every texel the program finds the surface point under it (a ray from the mapping's axis or
// centre, outwards, outermost hit), evaluates the style's regions there, and writes the texel.
// Head frame (libcgal-demo's head.off): Y up, the face towards -X, eyes at y ≈ 12.65,
// z ≈ ±2.0, chin at y ≈ 6, nose tip at (-7.3, 10.9, 0).
#include "hair/Error.h"
#include "hair/Mapping.h"
#include "hair/MeshIO.h"
#include "hair/MeshPreparation.h"
#include "hair/Rng.h"
#include "hair/Style.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <optional>
#include <string>

namespace
{
struct Hit
{
  glm::vec3 position;
  glm::vec3 normal;
};

/// Outermost intersection of the ray o + t·d (t > 0) with the mesh (Möller–Trumbore).
std::optional<Hit> outermostHit(const hair::TriangleMesh& mesh, const glm::vec3& o, const glm::vec3& d)
{
  float best = -1.0f;
  std::size_t bestFace = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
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
    const std::uint64_t key = hair::hashKey(hair::hashKey(hair::hashKey(seed, static_cast<std::uint64_t>(c.x + 4096)),
      static_cast<std::uint64_t>(c.y + 4096)), static_cast<std::uint64_t>(c.z + 4096));
    const float value = hair::KeyedRandom(key).uniform();
    const float weight = (o.x ? w.x : 1.0f - w.x) * (o.y ? w.y : 1.0f - w.y) * (o.z ? w.z : 1.0f - w.z);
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

/// Full beard with moustache: chin, jaw, cheeks and sideburns, the lips left bare.
TexelValue fullBeard(const Hit& h)
{
  const glm::vec3 p = h.position;
  const float a = std::abs(azimuth(p));
  TexelValue t;
  // Upper edge: the cheek line, rising from the mouth corners to the sideburns.
  const float top = 8.9f + 2.2f * smoothstep(0.55f, 1.45f, a);
  // The back edge slants: sideburns narrow towards the ear.
  const float back = 1.6f - 0.2f * smoothstep(7.5f, 11.0f, p.y);
  const float inside = smoothstep(3.6f, 4.4f, p.y) * (1.0f - smoothstep(top - 0.35f, top + 0.15f, p.y)) *
    (1.0f - smoothstep(back - 0.15f, back, a));
  // The lips: bare.
  const float lips = (1.0f - smoothstep(0.28f, 0.42f, a)) * smoothstep(7.75f, 7.95f, p.y) *
    (1.0f - smoothstep(8.75f, 8.95f, p.y)) * smoothstep(-5.6f, -6.0f, p.x);
  // Moustache: between the upper lip and the nose.
  const float moustache = (1.0f - smoothstep(0.42f, 0.58f, a)) * smoothstep(8.8f, 9.0f, p.y) *
    (1.0f - smoothstep(9.75f, 9.95f, p.y)) * smoothstep(-5.2f, -5.8f, p.x);
  const float beard = inside * (1.0f - lips);
  t.density = std::max(beard, moustache);
  // Longest at the chin, shorter on the cheeks; the moustache is trimmed.
  const float chin = 1.0f - smoothstep(0.2f, 1.0f, a);
  const float beardLength = 0.3f + 0.45f * chin * (1.0f - smoothstep(5.0f, 8.5f, p.y)) +
    0.08f * noise(p, 1.5f, 3);
  t.length = moustache > beard ? 0.35f : beardLength;
  t.colour = beardColour(p);
  // Combed down along the face; the moustache down and out to the sides.
  t.comb = moustache > beard ? glm::vec3(-0.1f, -0.9f, 0.5f * std::copysign(1.0f, p.z))
                             : glm::vec3(-0.3f * chin, -1.6f, 0.0f);
  return t;
}

/// Goatee: chin and moustache joined at the mouth corners.
TexelValue goatee(const Hit& h)
{
  const glm::vec3 p = h.position;
  const float a = std::abs(azimuth(p));
  TexelValue t = fullBeard(h);
  const float chinPatch = (1.0f - smoothstep(0.45f, 0.6f, a)) * (1.0f - smoothstep(9.8f, 10.0f, p.y)) *
    smoothstep(4.8f, 5.4f, p.y);
  t.density *= chinPatch;
  t.colour = glm::vec3(0.08f, 0.06f, 0.05f) + 0.05f * noise(p, 2.0f, 5);
  return t;
}

/// Stubble that grows: short at time 0, a growth-rate map makes it a beard over time.
TexelValue growingBeard(const Hit& h)
{
  TexelValue t = fullBeard(h);
  t.growth = t.density > 0.0f ? 0.5f + 0.5f * (1.0f - smoothstep(0.2f, 1.2f, std::abs(azimuth(h.position)))) : 0.0f;
  t.length = t.density > 0.0f ? 0.04f : 0.0f;
  return t;
}

/// Eyebrows: arched bands above the eyes, combed out towards the temples and slightly up.
TexelValue eyebrows(const Hit& h)
{
  const glm::vec3 p = h.position;
  TexelValue t;
  const float z = std::abs(p.z);
  const float along = (z - 0.75f) / 2.6f; // 0 at the inner end, 1 at the outer end
  if (p.x > -3.0f || along < -0.1f || along > 1.1f)
  {
    return t;
  }
  const float centre = 13.45f + 0.35f * std::sin(glm::pi<float>() * std::clamp(along * 0.9f + 0.1f, 0.0f, 1.0f));
  const float halfWidth = 0.28f * (1.0f - 0.5f * along);
  const float band = 1.0f - smoothstep(halfWidth * 0.6f, halfWidth, std::abs(p.y - centre));
  const float ends = smoothstep(-0.05f, 0.05f, along) * (1.0f - smoothstep(0.9f, 1.05f, along));
  t.density = band * ends;
  t.length = 0.3f + 0.15f * (1.0f - along);
  t.colour = glm::vec3(0.12f, 0.08f, 0.05f) + 0.06f * noise(p, 3.0f, 11);
  // Inner hairs point up, outer ones sweep out towards the temple.
  t.comb = glm::vec3(0.0f, 0.6f * (1.0f - along) + 0.2f, std::copysign(1.2f * along + 0.3f, p.z));
  return t;
}

/// Scalp hair: above a hairline high on the forehead, low at the nape; combed back and down.
TexelValue scalp(const Hit& h)
{
  const glm::vec3 p = h.position;
  const float a = std::abs(azimuth(p));
  TexelValue t;
  const float front = 15.0f;
  const float temple = 13.2f;
  const float aboveEar = 12.2f;
  const float nape = 6.5f;
  float hairline = a < 1.2f ? glm::mix(front, temple, smoothstep(0.0f, 1.2f, a))
    : a < 1.75f          ? glm::mix(temple, aboveEar, smoothstep(1.2f, 1.75f, a))
                         : glm::mix(aboveEar, nape, smoothstep(1.75f, 2.6f, a));
  t.density = smoothstep(hairline - 0.1f, hairline + 0.4f, p.y);
  t.length = 0.8f + 0.2f * noise(p, 0.7f, 13);
  t.colour = glm::mix(glm::vec3(0.10f, 0.06f, 0.035f), glm::vec3(0.30f, 0.17f, 0.08f), noise(p, 0.5f, 17));
  t.comb = glm::vec3(0.9f, -0.2f, 0.0f); // towards the back of the head
  return t;
}

void paint(hair::Style& style, const hair::TriangleMesh& mesh, const Region& region, int size)
{
  style.placement.image = hair::Image(size, size, 3, 0.0f);
  style.colour.image = hair::Image(size, size, 3, 0.0f);
  style.comb.image = hair::Image(size, size, 3, 0.0f);
  const hair::ResolvedMapping mapping = hair::resolveMapping(style.mapping, mesh);
  const float comb = style.growth.combScale;
  for (int y = 0; y < size; ++y)
  {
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
        origin = mapping.centre + (mapping.heightMin + v * (mapping.heightMax - mapping.heightMin)) * mapping.axis;
        direction = around;
      }
      const std::optional<Hit> hit = outermostHit(mesh, origin, direction);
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
} // namespace

int main(int argc, char** argv)
{
  if (argc != 3)
  {
    std::cerr << "usage: follicle-make-styles HEAD.off OUTPUT_DIR\n";
    return 2;
  }
  try
  {
    const hair::TriangleMesh head = hair::prepareMesh(hair::readOff(argv[1]));
    const std::string out = argv[2];
    const auto make = [&](const std::string& name, const std::string& title, const Region& region,
                        const std::function<void(hair::Style&)>& tune)
    {
      hair::Style style = hair::makeEmptyStyle(256);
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
      tune(style);
      paint(style, head, region, 256);
      hair::saveStyle(style, out + "/" + name + "/style.json");
      std::cout << "wrote " << out << "/" << name << "\n";
    };
    make("full-beard", "Full beard with moustache", fullBeard, [](hair::Style&) {});
    make("goatee", "Goatee", goatee, [](hair::Style&) {});
    make("growing-beard", "Beard growing over time", growingBeard, [](hair::Style& s)
      {
        s.growth.maxGrowthRate = 1.0f;
        s.growth.time = 0.0f;
      });
    make("eyebrows", "Eyebrows", eyebrows, [](hair::Style& s)
      {
        s.growth.maxLength = 1.0f;
        s.growth.maxDensity = 14.0f;
        s.growth.stiffness = 20.0f;
        s.growth.directionJitter = 0.15f;
        s.growth.combScale = 2.0f;
      });
    make("scalp", "Scalp hair", scalp, [](hair::Style& s)
      {
        s.mapping.kind = hair::MappingKind::Spherical;
        s.growth.maxLength = 6.0f;
        s.growth.maxDensity = 3.0f;
        s.growth.stiffness = 3.0f;
        s.volume.fitScale = 0.92f;
      });
  }
  catch (const hair::Error& e)
  {
    std::cerr << "follicle-make-styles: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
