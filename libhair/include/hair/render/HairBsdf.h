#pragma once
/**
 * @file HairBsdf.h
 * @brief The far-field hair fibre scattering model of Chiang, Bitterli, Tappan and Burley,
 * "A Practical and Controllable Hair and Fur Model for Production Path Tracing" (2016).
 *
 * A fibre is a rough dielectric cylinder (refractive index η) with absorbing interior (σa per
 * unit radius). Light leaves it along lobes p = 0 (R, reflected at the cuticle), 1 (TT, through
 * the fibre), 2 (TRT, one internal reflection) and a residual for p ≥ 3. Each lobe p is
 * M_p(θi, θo) · A_p(θo, h) · N_p(φ, h): a longitudinal lobe of variance v_p shifted by the
 * cuticle tilt α (R by −2α, TT by α, TRT by 4α), the attenuation by Fresnel and absorption, and
 * a trimmed-logistic azimuthal lobe around the Snell's-law exit angle. Roughnesses βm
 * (longitudinal) and βn (azimuthal) in (0, 1] map to v_p and the logistic scale by Chiang et
 * al.'s perceptual fits. pbrt-v4's HairBxDF implements the same model and was the reference.
 *
 * Directions are in the fibre's frame: x along the fibre, y and z across it; sin θ = x and
 * φ = atan2(z, y). The offset h ∈ [−1, 1] says where across the fibre the ray that sees it hit:
 * h = sin γo, with the surface normal at the hit turned by −γo (about +x) from wo's projection
 * onto the y-z plane (see hairFrame()).
 *
 * Measure: evaluate() returns S(wo, wi) such that the radiance leaving along wo is
 * L(wo) = ∫ S(wo, wi) L(wi) dωi over the whole sphere — no cosine factor, the far-field
 * fibre's projected width is in M_p's normalisation. With σa = 0 every (wo, h) gives
 * ∫ S dω = 1 (the white furnace). The model is reciprocal where its approximations allow:
 * averaged over h, with no tilt and |sin θi| = |sin θo| (A_p and γt are evaluated at θo).
 */
#include "hair/core/ColourSpace.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>

namespace hair
{
/// What a fibre is made of and how rough it is (Chiang et al. 2016).
struct FibreParameters
{
  glm::vec3 absorption{ 0.0f };       ///< σa per unit radius, linear RGB, ≥ 0
  float longitudinalRoughness = 0.3f; ///< βm in (0, 1]
  float azimuthalRoughness = 0.3f;    ///< βn in (0, 1]
  float cuticleTiltDegrees = 2.0f;    ///< α: the scales' tilt, shifts the lobes along the fibre
  float refractiveIndex = 1.55f;      ///< η of keratin
};

/// σa of a fibre with these melanin concentrations (Chiang et al. 2016, after d'Eon et al.).
glm::vec3 absorptionFromMelanin(float eumelanin, float pheomelanin);

/**
 * σa whose multiply scattered colour is @p linearColour (linear RGB in (0, 1]) at azimuthal
 * roughness @p betaN: Chiang et al.'s fit, inverted. Channels are clamped to [1e-4, 1]; white
 * gives no absorption.
 */
glm::vec3 absorptionFromColour(const glm::vec3& linearColour, float betaN);

/// The linear colour absorptionFromColour() takes to @p absorption at @p betaN (its inverse):
/// what a fibre of that σa looks like, for shading that takes a colour (vtkHairStrandActor's
/// Marschner lobes).
glm::vec3 colourFromAbsorption(const glm::vec3& absorption, float betaN);

/// A direction chosen by HairBsdf::sample().
struct HairBsdfSample
{
  glm::vec3 wi{ 0.0f };    ///< unit, fibre frame
  glm::vec3 value{ 0.0f }; ///< evaluate(wo, wi)
  float pdf = 0.0f;        ///< per unit solid angle, pdf(wo, wi)
};

/**
 * @class HairBsdf
 * @brief The scattering of one fibre seen at offset h, in the fibre frame (see the file).
 */
class HairBsdf
{
public:
  /// Lobes with their own M_p and N_p: R, TT, TRT. The residual p ≥ 3 is uniform in φ.
  static constexpr int kLobes = 3;

  /// @p h is clamped to [−1, 1], roughnesses to [0.01, 1].
  HairBsdf(const FibreParameters& fibre, float h);

  /// S(wo, wi) for unit @p wo and @p wi (see the file for the measure).
  glm::vec3 evaluate(const glm::vec3& wo, const glm::vec3& wi) const;

  /// S(wo, wi) and, in @p pdf, the density sample() draws @p wi with: one pass for both.
  glm::vec3 evaluate(const glm::vec3& wo, const glm::vec3& wi, float& pdf) const;

  /// The density sample() draws @p wi with, per unit solid angle.
  float pdf(const glm::vec3& wo, const glm::vec3& wi) const;

  /// The same fibre seen at another offset @p h (cheaper than constructing it anew).
  HairBsdf atOffset(float h) const;

  /**
   * Chooses wi: a lobe by its share of the attenuation (with @p uLobe), then θi from its M_p
   * and φ from its N_p (with @p u and what is left of @p uLobe). All three in [0, 1).
   */
  HairBsdfSample sample(const glm::vec3& wo, float uLobe, const glm::vec2& u) const;

  /// A_p for p = 0..3 at wo's cos θo (the last one is the whole residual p ≥ 3).
  std::array<glm::vec3, kLobes + 1> attenuations(float cosThetaO) const;

  /// The longitudinal variances v_p, p = 0..3.
  const std::array<float, kLobes + 1>& longitudinalVariances() const { return variance_; }
  /// The logistic scale s of N_p.
  float logisticScale() const { return scale_; }

private:
  struct Angles;
  Angles anglesOf(const glm::vec3& wo) const;
  std::array<glm::vec3, kLobes + 1> attenuationsOf(const Angles& o) const;
  float lobeDensity(const Angles& o, float sinThetaI, float cosThetaI, float phi, int p) const;
  static std::array<float, kLobes + 1> lobeProbabilities(
    const std::array<glm::vec3, kLobes + 1>& attenuation);

  FibreParameters fibre_;
  float h_ = 0.0f;
  float gammaO_ = 0.0f;
  std::array<float, kLobes + 1> variance_{};
  float scale_ = 0.0f;
  /// sin and cos of the lobes' longitudinal shifts: R −2α, TT α, TRT 4α.
  std::array<float, kLobes> shiftSin_{};
  std::array<float, kLobes> shiftCos_{};
};

/**
 * @brief The fibre frame at a hit: the tangent @p tangent (unit), the surface normal there
 * @p normal (unit, across the fibre) and the outgoing direction @p wo (unit, towards where the
 * light goes). Gives the offset h and the basis x = tangent, y = wo across the fibre, z = x × y.
 */
struct HairFrame
{
  glm::vec3 x{ 1, 0, 0 };
  glm::vec3 y{ 0, 1, 0 };
  glm::vec3 z{ 0, 0, 1 };
  float h = 0.0f;

  static HairFrame at(const glm::vec3& tangent, const glm::vec3& normal, const glm::vec3& wo);
  glm::vec3 toLocal(const glm::vec3& w) const;
  glm::vec3 toWorld(const glm::vec3& w) const;
};
} // namespace hair
