#include "hair/core/Error.h"
#include "hair/mapping/Distortion.h"
#include "hair/mapping/Mapping.h"
#include "hair/surface/ParametricSurface.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

namespace
{
/// A unit plane of n × n quads in z = 0 with uvs = (x, y), optionally sheared in 3D.
hair::TriangleMesh plane(int n, float sx = 1.0f, float sy = 1.0f)
{
  hair::TriangleMesh mesh;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const float u = static_cast<float>(i) / n;
      const float v = static_cast<float>(j) / n;
      mesh.positions.emplace_back(sx * u, sy * v, 0.0f);
      mesh.uvs.emplace_back(u, v);
    }
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const auto a = static_cast<std::uint32_t>(j * (n + 1) + i);
      const auto b = a + 1;
      const auto c = a + static_cast<std::uint32_t>(n + 1);
      mesh.faces.push_back({ a, b, c + 1 });
      mesh.faces.push_back({ a, c + 1, c });
    }
  }
  return mesh;
}

/// Per band of @p bands equal angles over a full turn (or pole to pole for latitudes): the
/// area-weighted normalised area factor of its faces, passed with the band's middle angle to
/// @p constantOf. Faces are binned by @p angleOf their centroid.
template<class AngleOf, class ConstantOf>
std::vector<double> bandConstants(const hair::TriangleMesh& mesh,
  const hair::DistortionReport& r,
  int bands,
  AngleOf angleOf,
  ConstantOf constantOf)
{
  double lo = 1e30;
  double hi = -1e30;
  std::vector<double> angles;
  for (const auto& face : mesh.faces)
  {
    angles.push_back(angleOf(
      (mesh.positions[face[0]] + mesh.positions[face[1]] + mesh.positions[face[2]]) / 3.0f));
    lo = std::min(lo, angles.back());
    hi = std::max(hi, angles.back());
  }
  const double range = hi - lo > 3.5 ? 2.0 * M_PI : M_PI; // full turn or pole to pole
  const double start = range > 4.0 ? -M_PI : -M_PI / 2.0;
  std::vector<double> weighted(static_cast<std::size_t>(bands), 0.0);
  std::vector<double> area(static_cast<std::size_t>(bands), 0.0);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    if (!std::isfinite(r.areaLog2[f]))
    {
      continue;
    }
    const auto& face = mesh.faces[f];
    const double a = 0.5 *
      glm::length(glm::cross(mesh.positions[face[1]] - mesh.positions[face[0]],
        mesh.positions[face[2]] - mesh.positions[face[0]]));
    const auto band = static_cast<std::size_t>(
      std::clamp(static_cast<int>((angles[f] - start) / range * bands), 0, bands - 1));
    weighted[band] += std::exp2(r.areaLog2[f]) * a;
    area[band] += a;
  }
  std::vector<double> constants;
  for (int b = 0; b < bands; ++b)
  {
    const auto band = static_cast<std::size_t>(b);
    if (area[band] > 0.0)
    {
      constants.push_back(
        constantOf(start + (b + 0.5) * range / bands, weighted[band] / area[band]));
    }
  }
  return constants;
}

hair::ResolvedMapping mappingOf(hair::MappingKind kind, const hair::TriangleMesh& mesh)
{
  hair::MappingParameters p;
  p.kind = kind;
  return hair::resolveMapping(p, mesh);
}
} // namespace

TEST(Distortion, PlaneWithIdentityUvsHasNone)
{
  const hair::TriangleMesh mesh = plane(16);
  const hair::DistortionReport r =
    hair::computeDistortion(mesh, mappingOf(hair::MappingKind::ExplicitUV, mesh));
  ASSERT_EQ(r.areaLog2.size(), mesh.faces.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    EXPECT_NEAR(r.areaLog2[f], 0.0f, 0.02f);
    EXPECT_NEAR(r.stretchL2[f], 1.0f, 0.02f);
    EXPECT_NEAR(r.stretchLinf[f], 1.0f, 0.02f);
    EXPECT_NEAR(r.angle[f], 1.0f, 0.02f);
  }
  EXPECT_NEAR(r.areaRatioMaxOverMin, 1.0, 0.02);
  EXPECT_NEAR(r.stretchL2Norm, 1.0, 0.02);
  EXPECT_EQ(r.flippedFaces, 0u);
  EXPECT_EQ(r.overlappingFaces, 0u);
  EXPECT_EQ(r.degenerateFaces, 0u);
  EXPECT_NEAR(r.texelCoverage, 1.0, 0.01);
}

TEST(Distortion, AnisotropicScaleIsStretchNotArea)
{
  // A 2 × 0.5 rectangle on the unit square: the same area, stretched 2:1 (Γ = 2, γ = 0.5).
  const hair::TriangleMesh mesh = plane(8, 2.0f, 0.5f);
  const hair::DistortionReport r =
    hair::computeDistortion(mesh, mappingOf(hair::MappingKind::ExplicitUV, mesh));
  EXPECT_NEAR(r.areaLog2Abs.max, 0.0, 1e-3);
  EXPECT_NEAR(r.angleSummary.mean, 4.0, 1e-3);
  EXPECT_NEAR(r.stretchLinfSummary.max, 2.0, 1e-3);
  EXPECT_NEAR(r.stretchL2Summary.mean, std::sqrt((4.0 + 0.25) / 2.0), 1e-3);
}

TEST(Distortion, ToriOfThreeAspectRatiosMeasureTheirAnalyticAreaRatio)
{
  // The tori a lab compares, made by name with their dimensions: under their own (u, v) the
  // measured area max/min is (R + r)/(R − r), the outer equator's area element over the inner's.
  for (const auto& [R, rr] :
    { std::pair{ 8.0f, 3.0f }, std::pair{ 8.0f, 1.0f }, std::pair{ 4.0f, 3.0f } })
  {
    hair::ParametricParameters dimensions;
    dimensions.majorRadius = R;
    dimensions.minorRadius = rr;
    const auto torus = hair::makeParametricSurface("torus", dimensions);
    const hair::TriangleMesh mesh = torus->tessellate(96, 48);
    const hair::DistortionReport r =
      hair::computeDistortion(mesh, mappingOf(hair::MappingKind::Parametric, mesh));
    const double expected = (static_cast<double>(R) + rr) / (static_cast<double>(R) - rr);
    EXPECT_NEAR(r.areaRatioMaxOverMin / expected, 1.0, 1e-3) << "R " << R << ", r " << rr;
    ASSERT_TRUE(torus->analyticAreaRatio().has_value());
    EXPECT_NEAR(*torus->analyticAreaRatio(), expected, 1e-12);
    // The report carries the surface and its dimensions beside the measured ratio.
    const nlohmann::json json =
      nlohmann::json::parse(hair::distortionToJson(r, "torus", "parametric", torus.get()));
    EXPECT_EQ(json.at("surface_parameters").at("kind"), "torus");
    EXPECT_EQ(json.at("surface_parameters").at("major_radius").get<float>(), R);
    EXPECT_EQ(json.at("surface_parameters").at("minor_radius").get<float>(), rr);
    EXPECT_NEAR(json.at("analytic_area_ratio_max_over_min").get<double>(), expected, 1e-9);
    EXPECT_EQ(json.at("area_ratio_max_over_min").get<double>(), r.areaRatioMaxOverMin);
  }
}

TEST(Distortion, TorusOwnParametersAreaRatioIsExact)
{
  const float R = 8.0f;
  const float rr = 3.0f;
  const hair::TorusSurface torus(R, rr);
  const hair::TriangleMesh mesh = torus.tessellate(96, 48);
  const hair::DistortionReport r =
    hair::computeDistortion(mesh, mappingOf(hair::MappingKind::Parametric, mesh));
  const double expected = (R + rr) / (R - rr);
  EXPECT_NEAR(r.areaRatioMaxOverMin / expected, 1.0, 0.02);
  EXPECT_EQ(r.flippedFaces, 0u);
  EXPECT_EQ(r.overlappingFaces, 0u);
  EXPECT_GT(r.texelCoverage, 0.99);
  // The factor of each band of faces around the tube follows 1 / (R + r cos θ), up to one
  // constant (bands, not faces: the two triangles of a trapezoid differ by their bases).
  const std::vector<double> constant = bandConstants(
    mesh,
    r,
    48,
    [&](const glm::vec3& c) { return std::atan2(c.y, std::hypot(c.x, c.z) - R); },
    [&](double theta, double factor) { return factor * (R + rr * std::cos(theta)); });
  ASSERT_EQ(constant.size(), 48u);
  const auto [lo, hi] = std::minmax_element(constant.begin(), constant.end());
  EXPECT_LT(*hi / *lo, 1.02);
}

TEST(Distortion, SphereUnderSphericalMappingFollowsCosLatitude)
{
  const hair::SphereSurface sphere(8.0f);
  const hair::TriangleMesh mesh = sphere.tessellate(128, 64);
  const hair::DistortionReport r =
    hair::computeDistortion(mesh, mappingOf(hair::MappingKind::Spherical, mesh));
  // Per band of latitude (both triangles of each trapezoid): surface per texture area =
  // 1 / factor ∝ cos(latitude). The bands next to the poles are left out: there the chords
  // cut the sphere's area by more than 2%.
  std::vector<double> constant = bandConstants(
    mesh,
    r,
    64,
    [](const glm::vec3& c) { return std::asin(c.y / glm::length(c)); },
    [](double latitude, double factor) { return 1.0 / (factor * std::cos(latitude)); });
  ASSERT_EQ(constant.size(), 64u);
  constant = std::vector<double>(constant.begin() + 4, constant.end() - 4);
  const auto [lo, hi] = std::minmax_element(constant.begin(), constant.end());
  EXPECT_LT(*hi / *lo, 1.02);
  // The cosine itself is a strong variation, so the check above could fail.
  EXPECT_GT(r.areaRatioMaxOverMin, 2.0);
  EXPECT_EQ(r.overlappingFaces, 0u);
}

TEST(Distortion, FoldsAndOverlapsAreFound)
{
  hair::TriangleMesh mesh = plane(4);
  const hair::DistortionReport clean =
    hair::computeDistortion(mesh, mappingOf(hair::MappingKind::ExplicitUV, mesh));
  ASSERT_EQ(clean.overlappingFaces, 0u);
  // Pull one interior vertex across its neighbours in texture space: faces fold over.
  mesh.uvs[6] = glm::vec2(0.6f, 0.6f);
  const hair::DistortionReport folded =
    hair::computeDistortion(mesh, mappingOf(hair::MappingKind::ExplicitUV, mesh));
  EXPECT_GT(folded.flippedFaces, 0u);
  EXPECT_GT(folded.overlappingFaces, 0u);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    const auto& face = mesh.faces[f];
    const bool touches = face[0] == 6 || face[1] == 6 || face[2] == 6;
    if (folded.flags[f] & hair::kFaceFlipped)
    {
      EXPECT_TRUE(touches) << f;
    }
  }
}

TEST(Distortion, WrappingMappingSeamIsNotAnOverlap)
{
  // The torus under cylindrical mapping: its seam must not count, but the inner and outer halves
  // of the tube share (u, v) and must.
  const hair::TorusSurface torus(8.0f, 3.0f);
  const hair::TriangleMesh mesh = torus.tessellate(96, 48);
  const hair::DistortionReport cylindrical =
    hair::computeDistortion(mesh, mappingOf(hair::MappingKind::Cylindrical, mesh));
  EXPECT_GT(cylindrical.overlappingFaces, mesh.faces.size() / 2);
  hair::CylinderSurface cylinder(7.0f, 16.0f);
  const hair::TriangleMesh tube = cylinder.tessellate(96, 16);
  const hair::DistortionReport own =
    hair::computeDistortion(tube, mappingOf(hair::MappingKind::Cylindrical, tube));
  EXPECT_EQ(own.overlappingFaces, 0u);
  EXPECT_EQ(own.flippedFaces, 0u);
  EXPECT_NEAR(own.areaRatioMaxOverMin, 1.0, 0.02);
  EXPECT_GT(own.texelCoverage, 0.99);
}

TEST(Distortion, RejectsMismatchedCoordinates)
{
  const hair::TriangleMesh mesh = plane(2);
  EXPECT_THROW(hair::computeDistortion(mesh, std::vector<hair::FaceTexCoords>(3)), hair::Error);
}

TEST(Distortion, JsonAndCsvNameTheMetrics)
{
  const hair::TriangleMesh mesh = plane(2);
  const hair::DistortionReport r =
    hair::computeDistortion(mesh, mappingOf(hair::MappingKind::ExplicitUV, mesh));
  const nlohmann::json json = nlohmann::json::parse(hair::distortionToJson(r, "plane", "uv"));
  for (const char* key : { "area_log2_abs", "stretch_l2", "stretch_linf", "angle" })
  {
    EXPECT_TRUE(json.at(key).at("p95").is_number()) << key;
  }
  EXPECT_EQ(json.at("area_log2_abs").at("mean").get<double>(), r.areaLog2Abs.mean);
  EXPECT_EQ(json.at("texel_coverage").get<double>(), r.texelCoverage);
  EXPECT_EQ(json.at("overlapping_faces"), 0);
  EXPECT_EQ(json.at("mapping"), "uv");
  // A name that is not UTF-8 (a file name) is written, with replacement characters.
  EXPECT_NO_THROW(
    nlohmann::json::parse(hair::distortionToJson(r, std::string("pl") + char(0xff) + "ane", "uv")));
  const std::string csv = hair::distortionFacesToCsv(r);
  EXPECT_EQ(
    static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), mesh.faces.size() + 1);
}
