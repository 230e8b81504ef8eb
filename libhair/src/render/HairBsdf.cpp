// The Chiang et al. 2016 hair BSDF (HairBsdf.h); the equations are the paper's, checked against
// pbrt-v4's HairBxDF.
#include "hair/render/HairBsdf.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hair
{
namespace
{
constexpr float kPi = std::numbers::pi_v<float>;

float safeSqrt(float x)
{
  return std::sqrt(std::max(0.0f, x));
}

float safeAsin(float x)
{
  return std::asin(std::clamp(x, -1.0f, 1.0f));
}

/// The modified Bessel function I0 by its power series, Σ (x²/4)^k / (k!)², in double.
double besselI0(double x)
{
  const double q = 0.25 * x * x;
  double term = 1.0;
  double sum = 1.0;
  for (int k = 1; k < 64; ++k)
  {
    term *= q / (static_cast<double>(k) * k);
    sum += term;
    if (term < 1e-12 * sum)
    {
      break;
    }
  }
  return sum;
}

/// log I0(x): the series up to 12, then the asymptotic expansion x − ½ log(2πx) + 1/(8x).
double logBesselI0(double x)
{
  if (x > 12.0)
  {
    return x + 0.5 * (-std::log(2.0 * std::numbers::pi) - std::log(x) + 1.0 / (8.0 * x));
  }
  return std::log(besselI0(x));
}

/**
 * d'Eon et al.'s longitudinal lobe, normalised so that ∫ M cos θi dθi = 1 over [−π/2, π/2]:
 * M = exp(−sin θi sin θo / v) I0(cos θi cos θo / v) / (2 v sinh(1/v)), through logarithms for
 * small v where sinh and I0 overflow.
 */
float longitudinal(float cosThetaI, float cosThetaO, float sinThetaI, float sinThetaO, float v)
{
  const double a = static_cast<double>(cosThetaI) * cosThetaO / v;
  const double b = static_cast<double>(sinThetaI) * sinThetaO / v;
  if (v <= 0.1f)
  {
    // 1 / (2 v sinh(1/v)) ≈ exp(−1/v) / v for small v.
    return static_cast<float>(std::exp(logBesselI0(a) - b - 1.0 / v - std::log(double{ v })));
  }
  return static_cast<float>(std::exp(-b) * besselI0(a) / (2.0 * v * std::sinh(1.0 / v)));
}

/// Fresnel reflectance of unpolarised light from outside a dielectric of index @p eta.
float fresnelDielectric(float cosThetaI, float eta)
{
  cosThetaI = std::clamp(cosThetaI, -1.0f, 1.0f);
  if (cosThetaI < 0.0f)
  {
    eta = 1.0f / eta;
    cosThetaI = -cosThetaI;
  }
  const float sin2ThetaT = (1.0f - cosThetaI * cosThetaI) / (eta * eta);
  if (sin2ThetaT >= 1.0f)
  {
    return 1.0f; // total internal reflection
  }
  const float cosThetaT = safeSqrt(1.0f - sin2ThetaT);
  const float parallel = (eta * cosThetaI - cosThetaT) / (eta * cosThetaI + cosThetaT);
  const float perpendicular = (cosThetaI - eta * cosThetaT) / (cosThetaI + eta * cosThetaT);
  return 0.5f * (parallel * parallel + perpendicular * perpendicular);
}

float logistic(float x, float s)
{
  x = std::abs(x);
  const float e = std::exp(-x / s);
  return e / (s * (1.0f + e) * (1.0f + e));
}

float logisticCdf(float x, float s)
{
  return 1.0f / (1.0f + std::exp(-x / s));
}

/// The logistic of scale @p s restricted to [−π, π] and renormalised.
float trimmedLogistic(float x, float s)
{
  return logistic(x, s) / (logisticCdf(kPi, s) - logisticCdf(-kPi, s));
}

float sampleTrimmedLogistic(float u, float s)
{
  const float low = logisticCdf(-kPi, s);
  const float k = logisticCdf(kPi, s) - low;
  const float x = -s * std::log(1.0f / (u * k + low) - 1.0f);
  return std::clamp(x, -kPi, kPi);
}

/// The azimuthal exit angle of lobe p by Snell's law: 2p γt − 2γo + pπ.
float exitAzimuth(int p, float gammaO, float gammaT)
{
  return 2.0f * static_cast<float>(p) * gammaT - 2.0f * gammaO + static_cast<float>(p) * kPi;
}

/// @p phi wrapped into [−π, π].
float wrapAngle(float phi)
{
  phi = std::remainder(phi, 2.0f * kPi);
  return std::clamp(phi, -kPi, kPi);
}

float average(const glm::vec3& c)
{
  return (c.x + c.y + c.z) / 3.0f;
}
} // namespace

glm::vec3 absorptionFromMelanin(float eumelanin, float pheomelanin)
{
  const glm::vec3 eu(0.419f, 0.697f, 1.37f);
  const glm::vec3 pheo(0.187f, 0.4f, 1.05f);
  return std::max(0.0f, eumelanin) * eu + std::max(0.0f, pheomelanin) * pheo;
}

namespace
{
/// Chiang et al. 2016's fit: a fibre of absorption σa at roughness βn looks exp(−√σa × this).
float colourFitDenominator(float betaN)
{
  const float b = std::clamp(betaN, 0.0f, 1.0f);
  const float b2 = b * b;
  const float b3 = b2 * b;
  return 5.969f - 0.215f * b + 2.532f * b2 - 10.73f * b3 + 5.574f * b2 * b2 + 0.245f * b2 * b3;
}
} // namespace

glm::vec3 colourFromAbsorption(const glm::vec3& absorption, float betaN)
{
  const float denominator = colourFitDenominator(betaN);
  glm::vec3 colour;
  for (int c = 0; c < 3; ++c)
  {
    colour[c] = std::exp(-std::sqrt(std::max(absorption[c], 0.0f)) * denominator);
  }
  return colour;
}

glm::vec3 absorptionFromColour(const glm::vec3& linearColour, float betaN)
{
  const float denominator = colourFitDenominator(betaN);
  glm::vec3 sigma;
  for (int c = 0; c < 3; ++c)
  {
    const float l = std::log(std::clamp(linearColour[c], 1e-4f, 1.0f)) / denominator;
    sigma[c] = l * l;
  }
  return sigma;
}

/// What every lobe needs of wo.
struct HairBsdf::Angles
{
  float sinThetaO = 0.0f;
  float cosThetaO = 1.0f;
  float phiO = 0.0f;
  float gammaT = 0.0f;
  glm::vec3 transmittance{ 1.0f }; ///< of one chord through the fibre
};

HairBsdf::HairBsdf(const FibreParameters& fibre, float h)
  : fibre_(fibre)
  , h_(std::clamp(h, -1.0f, 1.0f))
  , gammaO_(safeAsin(h_))
{
  const float bm = std::clamp(fibre.longitudinalRoughness, 0.01f, 1.0f);
  const float bn = std::clamp(fibre.azimuthalRoughness, 0.01f, 1.0f);
  fibre_.longitudinalRoughness = bm;
  fibre_.azimuthalRoughness = bn;
  // Chiang et al.'s fits: v from βm (TT narrower, TRT and beyond wider), s from βn.
  const float root = 0.726f * bm + 0.812f * bm * bm + 3.7f * std::pow(bm, 20.0f);
  variance_[0] = root * root;
  variance_[1] = 0.25f * variance_[0];
  variance_[2] = 4.0f * variance_[0];
  variance_[3] = variance_[2];
  const float sqrtPiOver8 = std::sqrt(kPi / 8.0f);
  scale_ = sqrtPiOver8 * (0.265f * bn + 1.194f * bn * bn + 5.372f * std::pow(bn, 22.0f));

  const float alpha = fibre.cuticleTiltDegrees * kPi / 180.0f;
  const std::array<float, kLobes> shifts{ -2.0f * alpha, alpha, 4.0f * alpha };
  for (int p = 0; p < kLobes; ++p)
  {
    shiftSin_[p] = std::sin(shifts[p]);
    shiftCos_[p] = std::cos(shifts[p]);
  }
}

HairBsdf::Angles HairBsdf::anglesOf(const glm::vec3& wo) const
{
  Angles o;
  o.sinThetaO = std::clamp(wo.x, -1.0f, 1.0f);
  o.cosThetaO = safeSqrt(1.0f - o.sinThetaO * o.sinThetaO);
  o.phiO = std::atan2(wo.z, wo.y);
  const float eta = fibre_.refractiveIndex;
  // The refracted ray: its longitudinal angle, and the modified index of the normal plane.
  const float sinThetaT = o.sinThetaO / eta;
  const float cosThetaT = safeSqrt(1.0f - sinThetaT * sinThetaT);
  const float etaPrime =
    safeSqrt(eta * eta - o.sinThetaO * o.sinThetaO) / std::max(o.cosThetaO, 1e-6f);
  const float sinGammaT = h_ / etaPrime;
  const float cosGammaT = safeSqrt(1.0f - sinGammaT * sinGammaT);
  o.gammaT = safeAsin(sinGammaT);
  const float chord = 2.0f * cosGammaT / std::max(cosThetaT, 1e-6f);
  o.transmittance = glm::exp(-fibre_.absorption * chord);
  return o;
}

std::array<glm::vec3, HairBsdf::kLobes + 1> HairBsdf::attenuations(float cosThetaO) const
{
  const float cosThetaClamped = std::clamp(cosThetaO, 0.0f, 1.0f);
  return attenuationsOf(
    anglesOf(glm::vec3(safeSqrt(1.0f - cosThetaClamped * cosThetaClamped), cosThetaClamped, 0.0f)));
}

std::array<glm::vec3, HairBsdf::kLobes + 1> HairBsdf::attenuationsOf(const Angles& o) const
{
  const float cosGammaO = safeSqrt(1.0f - h_ * h_);
  const float f = fresnelDielectric(o.cosThetaO * cosGammaO, fibre_.refractiveIndex);
  const glm::vec3& t = o.transmittance;
  std::array<glm::vec3, kLobes + 1> a;
  a[0] = glm::vec3(f);
  a[1] = (1.0f - f) * (1.0f - f) * t;
  a[2] = a[1] * t * f;
  // Every further internal reflection multiplies by T f: the geometric series' sum.
  a[3] = a[2] * f * t / glm::max(glm::vec3(1.0f) - t * f, glm::vec3(1e-6f));
  return a;
}

float HairBsdf::lobeDensity(const Angles& o,
  float sinThetaI,
  float cosThetaI,
  float phi,
  int p) const
{
  if (p == kLobes)
  {
    return longitudinal(cosThetaI, o.cosThetaO, sinThetaI, o.sinThetaO, variance_[p]) /
      (2.0f * kPi);
  }
  // θo turned by the lobe's shift (cuticle tilt).
  const float sinThetaOp = o.sinThetaO * shiftCos_[p] + o.cosThetaO * shiftSin_[p];
  const float cosThetaOp = std::abs(o.cosThetaO * shiftCos_[p] - o.sinThetaO * shiftSin_[p]);
  const float m = longitudinal(cosThetaI, cosThetaOp, sinThetaI, sinThetaOp, variance_[p]);
  const float n = trimmedLogistic(wrapAngle(phi - exitAzimuth(p, gammaO_, o.gammaT)), scale_);
  return m * n;
}

glm::vec3 HairBsdf::evaluate(const glm::vec3& wo, const glm::vec3& wi) const
{
  float pdf = 0.0f;
  return evaluate(wo, wi, pdf);
}

glm::vec3 HairBsdf::evaluate(const glm::vec3& wo, const glm::vec3& wi, float& pdf) const
{
  const Angles o = anglesOf(wo);
  const float sinThetaI = std::clamp(wi.x, -1.0f, 1.0f);
  const float cosThetaI = safeSqrt(1.0f - sinThetaI * sinThetaI);
  const float phi = std::atan2(wi.z, wi.y) - o.phiO;
  const std::array<glm::vec3, kLobes + 1> a = attenuationsOf(o);
  const std::array<float, kLobes + 1> share = lobeProbabilities(a);
  glm::vec3 sum(0.0f);
  pdf = 0.0f;
  for (int p = 0; p <= kLobes; ++p)
  {
    const float density = lobeDensity(o, sinThetaI, cosThetaI, phi, p);
    sum += a[p] * density;
    pdf += share[p] * density;
  }
  return sum;
}

std::array<float, HairBsdf::kLobes + 1> HairBsdf::lobeProbabilities(
  const std::array<glm::vec3, kLobes + 1>& attenuation)
{
  std::array<float, kLobes + 1> share{};
  float total = 0.0f;
  for (int p = 0; p <= kLobes; ++p)
  {
    share[p] = average(attenuation[p]);
    total += share[p];
  }
  for (float& s : share)
  {
    s = total > 0.0f ? s / total : 1.0f / (kLobes + 1);
  }
  return share;
}

float HairBsdf::pdf(const glm::vec3& wo, const glm::vec3& wi) const
{
  float density = 0.0f;
  evaluate(wo, wi, density);
  return density;
}

HairBsdf HairBsdf::atOffset(float h) const
{
  HairBsdf other = *this;
  other.h_ = std::clamp(h, -1.0f, 1.0f);
  other.gammaO_ = safeAsin(other.h_);
  return other;
}

HairBsdfSample HairBsdf::sample(const glm::vec3& wo, float uLobe, const glm::vec2& u) const
{
  const Angles o = anglesOf(wo);
  const std::array<float, kLobes + 1> share = lobeProbabilities(attenuationsOf(o));
  // The lobe, and uLobe rescaled to [0, 1) within it for the azimuth.
  int p = 0;
  float below = 0.0f;
  while (p < kLobes && uLobe >= below + share[p])
  {
    below += share[p];
    ++p;
  }
  const float uAzimuth =
    std::clamp((uLobe - below) / std::max(share[p], 1e-12f), 0.0f, 1.0f - 1e-7f);

  float sinThetaOp = o.sinThetaO;
  float cosThetaOp = o.cosThetaO;
  if (p < kLobes)
  {
    sinThetaOp = o.sinThetaO * shiftCos_[p] + o.cosThetaO * shiftSin_[p];
    cosThetaOp = std::abs(o.cosThetaO * shiftCos_[p] - o.sinThetaO * shiftSin_[p]);
  }
  // θi from M_p: d'Eon et al.'s inversion of the lobe about −θo'.
  const float v = variance_[p];
  const float cosTheta =
    1.0f + v * std::log(std::max(u.x, 1e-5f) + (1.0f - u.x) * std::exp(-2.0f / v));
  const float sinTheta = safeSqrt(1.0f - cosTheta * cosTheta);
  const float cosPhi = std::cos(2.0f * kPi * u.y);
  const float sinThetaI =
    std::clamp(-cosTheta * sinThetaOp + sinTheta * cosPhi * cosThetaOp, -1.0f, 1.0f);
  const float cosThetaI = safeSqrt(1.0f - sinThetaI * sinThetaI);

  // φ from N_p around the lobe's exit azimuth; the residual is uniform.
  const float dphi = p < kLobes
    ? exitAzimuth(p, gammaO_, o.gammaT) + sampleTrimmedLogistic(uAzimuth, scale_)
    : 2.0f * kPi * uAzimuth;
  const float phiI = o.phiO + dphi;

  HairBsdfSample s;
  s.wi = glm::vec3(sinThetaI, cosThetaI * std::cos(phiI), cosThetaI * std::sin(phiI));
  s.value = evaluate(wo, s.wi, s.pdf);
  return s;
}

HairFrame HairFrame::at(const glm::vec3& tangent, const glm::vec3& normal, const glm::vec3& wo)
{
  HairFrame f;
  f.x = tangent;
  glm::vec3 across = wo - glm::dot(wo, tangent) * tangent;
  float length = glm::length(across);
  if (!(length > 1e-6f))
  {
    // wo along the fibre: any direction across it will do.
    const glm::vec3 other =
      std::abs(tangent.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
    across = glm::cross(tangent, other);
    length = glm::length(across);
  }
  f.y = across / length;
  f.z = glm::cross(f.x, f.y);
  // The normal across the fibre; h = sin γo, the normal being wo's projection turned by −γo.
  glm::vec3 n = normal - glm::dot(normal, tangent) * tangent;
  const float nLength = glm::length(n);
  f.h =
    nLength > 1e-6f ? std::clamp(glm::dot(glm::cross(n / nLength, f.y), f.x), -1.0f, 1.0f) : 0.0f;
  return f;
}

glm::vec3 HairFrame::toLocal(const glm::vec3& w) const
{
  return { glm::dot(w, x), glm::dot(w, y), glm::dot(w, z) };
}

glm::vec3 HairFrame::toWorld(const glm::vec3& w) const
{
  return w.x * x + w.y * y + w.z * z;
}
} // namespace hair
