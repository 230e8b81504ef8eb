#pragma once
/**
 * @file CylinderHair.h
 * @brief The shape-map tests' surface and groom: a tessellated cylinder about Y, and uniform hair
 * on it that grows along each root's normal (horizontal), so the tests can reason about every
 * strand alike.
 */
#include "hair/style/Style.h"
#include "hair/surface/ParametricSurface.h"
#include "hair/surface/TriangleMesh.h"

namespace follicle::test
{
/// A cylinder of radius 5 and height 10 about Y, @p around × @p along quads, without UVs (the
/// cylindrical mapping places the hair).
inline hair::TriangleMesh cylinderMesh(int around = 73, int along = 20)
{
  hair::TriangleMesh mesh = hair::CylinderSurface(5.0f, 10.0f).tessellate(around, along);
  mesh.uvs.clear();
  return mesh;
}

/**
 * Hair of painted density @p density and length @p length on every texel of a @p size × @p size
 * placement map, cylindrical mapping, colour 0.4, no comb, no jitter, no bounding volume, no
 * collision; max density, max length and gravity 1, 15 segments: the caller sets the rest.
 */
inline hair::Style uniformCylinderStyle(int size, float density, float length)
{
  hair::Style style;
  style.placement.image = hair::Image(size, size, 3, 0.0f);
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      style.placement.image.at(x, y, 0) = density;
      style.placement.image.at(x, y, 1) = length;
    }
  }
  style.colour.image = hair::Image(size, size, 3, 0.4f);
  style.comb.image = hair::Image(size, size, 3, 0.0f, hair::PixelEncoding::Float);
  style.growth.maxDensity = 1.0f;
  style.growth.maxLength = 1.0f;
  style.growth.segments = 15;
  style.growth.directionJitter = 0.0f;
  style.growth.lengthJitter = 0.0f;
  style.growth.colourJitter = 0.0f;
  style.growth.gravity = 1.0f;
  style.mapping.kind = hair::MappingKind::Cylindrical;
  style.volume.kind = hair::VolumeKind::None;
  style.collision.enabled = false;
  return style;
}
} // namespace follicle::test
