// The hair BSDF tested the pbrt way: properties, not snapshots. Energy conservation (white
// furnace), sampling consistent with evaluation, reciprocity where the model has it, and the
// lobes where Chiang et al. put them.
#include "hair/core/Rng.h"
#include "hair/render/HairBsdf.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace
{
using hair::FibreParameters;
using hair::HairBsdf;

constexpr double kPi = std::numbers::pi;

glm::vec3 direction(double sinTheta, double phi)
{
  const double cosTheta = std::sqrt(std::max(0.0, 1.0 - sinTheta * sinTheta));
  return glm::vec3(static_cast<float>(sinTheta),
    static_cast<float>(cosTheta * std::cos(phi)),
    static_cast<float>(cosTheta * std::sin(phi)));
}

glm::vec3 uniformSphere(hair::KeyedRandom& random)
{
  return direction(2.0 * random.uniform() - 1.0, 2.0 * kPi * random.uniform());
}

double mean(const glm::vec3& c)
{
  return (static_cast<double>(c.x) + c.y + c.z) / 3.0;
}

/**
 * ∫ f(wi) dω over the sphere by the midpoint rule in (θ, φ), dω = cos θ dθ dφ, with steps a
 * quarter of the narrowest lobe's width (the integrands are smooth and periodic in φ, so the
 * rule converges fast once it resolves them).
 */
template<typename F>
double integrateSphere(const HairBsdf& bsdf, const F& f)
{
  const double width = std::sqrt(bsdf.longitudinalVariances()[1]);
  const int nTheta = std::clamp(static_cast<int>(std::ceil(kPi / (0.25 * width))), 256, 1200);
  const int nPhi =
    std::clamp(static_cast<int>(std::ceil(2.0 * kPi / (0.25 * bsdf.logisticScale()))), 256, 2400);
  const double dTheta = kPi / nTheta;
  const double dPhi = 2.0 * kPi / nPhi;
  double sum = 0.0;
  for (int i = 0; i < nTheta; ++i)
  {
    const double theta = -0.5 * kPi + (i + 0.5) * dTheta;
    const double sinTheta = std::sin(theta);
    const double weight = std::cos(theta) * dTheta * dPhi;
    double row = 0.0;
    for (int j = 0; j < nPhi; ++j)
    {
      row += f(direction(sinTheta, -kPi + (j + 0.5) * dPhi));
    }
    sum += row * weight;
  }
  return sum;
}

const std::vector<float> kRoughnesses{ 0.1f, 0.3f, 0.5f, 0.7f, 0.9f, 1.0f };

TEST(HairBsdf, WhiteFurnaceEveryRoughness)
{
  // No absorption: every (wo, h) reflects all it receives, ∫ S dω = 1, within 1 %.
  hair::KeyedRandom random(42);
  double worst = 0.0;
  for (const float bm : kRoughnesses)
  {
    for (const float bn : kRoughnesses)
    {
      FibreParameters fibre;
      fibre.longitudinalRoughness = bm;
      fibre.azimuthalRoughness = bn;
      fibre.cuticleTiltDegrees = 2.0f;
      const float h = random.symmetric() * 0.95f;
      const glm::vec3 wo = direction(0.8 * random.symmetric(), 2.0 * kPi * random.uniform());
      const HairBsdf bsdf(fibre, h);
      const double energy =
        integrateSphere(bsdf, [&](const glm::vec3& wi) { return mean(bsdf.evaluate(wo, wi)); });
      EXPECT_NEAR(energy, 1.0, 0.01) << "βm " << bm << " βn " << bn << " h " << h;
      worst = std::max(worst, std::abs(energy - 1.0));
    }
  }
  RecordProperty("worst_deviation", std::to_string(worst));
}

TEST(HairBsdf, WhiteFurnaceByImportanceSampling)
{
  // The same furnace estimated from sample(): the mean of value / pdf over random wo and h.
  for (const float bm : kRoughnesses)
  {
    for (const float bn : kRoughnesses)
    {
      FibreParameters fibre;
      fibre.longitudinalRoughness = bm;
      fibre.azimuthalRoughness = bn;
      hair::KeyedRandom random(hair::hashKey(7, static_cast<std::uint64_t>(bm * 100 + bn * 10)));
      constexpr int kSamples = 20000;
      double sum = 0.0;
      for (int i = 0; i < kSamples; ++i)
      {
        const HairBsdf bsdf(fibre, random.symmetric());
        const glm::vec3 wo = uniformSphere(random);
        const hair::HairBsdfSample s =
          bsdf.sample(wo, random.uniform(), { random.uniform(), random.uniform() });
        ASSERT_GT(s.pdf, 0.0f);
        sum += mean(s.value) / s.pdf;
      }
      EXPECT_NEAR(sum / kSamples, 1.0, 0.01) << "βm " << bm << " βn " << bn;
    }
  }
}

TEST(HairBsdf, PdfIntegratesToOne)
{
  hair::KeyedRandom random(3);
  for (const float bm : { 0.1f, 0.4f, 1.0f })
  {
    for (const float bn : { 0.1f, 0.4f, 1.0f })
    {
      FibreParameters fibre;
      fibre.longitudinalRoughness = bm;
      fibre.azimuthalRoughness = bn;
      fibre.absorption = hair::absorptionFromMelanin(1.3f, 0.2f);
      const HairBsdf bsdf(fibre, random.symmetric());
      const glm::vec3 wo = direction(0.7 * random.symmetric(), 1.0);
      const double total =
        integrateSphere(bsdf, [&](const glm::vec3& wi) { return bsdf.pdf(wo, wi); });
      EXPECT_NEAR(total, 1.0, 0.01) << "βm " << bm << " βn " << bn;
    }
  }
}

TEST(HairBsdf, SamplingAgreesWithEvaluation)
{
  // What sample() returns is what evaluate() and pdf() say for that direction.
  hair::KeyedRandom random(11);
  for (int i = 0; i < 2000; ++i)
  {
    FibreParameters fibre;
    fibre.longitudinalRoughness = 0.1f + 0.9f * random.uniform();
    fibre.azimuthalRoughness = 0.1f + 0.9f * random.uniform();
    fibre.cuticleTiltDegrees = 5.0f * random.uniform();
    fibre.absorption = hair::absorptionFromMelanin(8.0f * random.uniform(), random.uniform());
    const HairBsdf bsdf(fibre, random.symmetric());
    const glm::vec3 wo = uniformSphere(random);
    const hair::HairBsdfSample s =
      bsdf.sample(wo, random.uniform(), { random.uniform(), random.uniform() });
    ASSERT_NEAR(glm::length(s.wi), 1.0f, 1e-4f);
    const float pdf = bsdf.pdf(wo, s.wi);
    EXPECT_NEAR(s.pdf, pdf, 2e-3f * pdf + 1e-5f);
    const glm::vec3 value = bsdf.evaluate(wo, s.wi);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(s.value[c], value[c], 2e-3f * value[c] + 1e-6f);
    }
  }
}

/// ∫ S(wo, wi) L(wi) dω with L a smooth, uneven environment.
float environment(const glm::vec3& wi)
{
  return 0.2f + std::max(0.0f, wi.y) * std::max(0.0f, wi.y) + 0.5f * (wi.x + 1.0f) * wi.z * wi.z;
}

TEST(HairBsdf, ImportanceAndUniformSamplingEstimatesAgree)
{
  // Two unbiased estimators of the same integral: importance sampling through sample() and
  // uniform sampling of the sphere through evaluate(). They must agree within their noise.
  hair::KeyedRandom random(2024);
  for (int config = 0; config < 12; ++config)
  {
    FibreParameters fibre;
    fibre.longitudinalRoughness = 0.2f + 0.8f * random.uniform();
    fibre.azimuthalRoughness = 0.2f + 0.8f * random.uniform();
    fibre.cuticleTiltDegrees = 3.0f * random.uniform();
    fibre.absorption = hair::absorptionFromMelanin(3.0f * random.uniform(), random.uniform());
    const float h = random.symmetric();
    const HairBsdf bsdf(fibre, h);
    const glm::vec3 wo = uniformSphere(random);

    constexpr int kImportance = 40000;
    double sumI = 0.0;
    double sumI2 = 0.0;
    for (int i = 0; i < kImportance; ++i)
    {
      const hair::HairBsdfSample s =
        bsdf.sample(wo, random.uniform(), { random.uniform(), random.uniform() });
      const double x = s.pdf > 0.0f ? mean(s.value) * environment(s.wi) / s.pdf : 0.0;
      sumI += x;
      sumI2 += x * x;
    }
    constexpr int kUniform = 400000;
    double sumU = 0.0;
    double sumU2 = 0.0;
    for (int i = 0; i < kUniform; ++i)
    {
      const glm::vec3 wi = uniformSphere(random);
      const double x = mean(bsdf.evaluate(wo, wi)) * environment(wi) * 4.0 * kPi;
      sumU += x;
      sumU2 += x * x;
    }
    const double meanI = sumI / kImportance;
    const double meanU = sumU / kUniform;
    const double errorI = std::sqrt((sumI2 / kImportance - meanI * meanI) / kImportance);
    const double errorU = std::sqrt((sumU2 / kUniform - meanU * meanU) / kUniform);
    const double tolerance = 4.0 * std::hypot(errorI, errorU) + 0.002 * meanU;
    EXPECT_NEAR(meanI, meanU, tolerance)
      << "βm " << fibre.longitudinalRoughness << " βn " << fibre.azimuthalRoughness;
    // Importance sampling is the sharper estimator: less variance per sample.
    EXPECT_LT(errorI * std::sqrt(double{ kImportance }), errorU * std::sqrt(double{ kUniform }));
  }
}

/// S averaged over the fibre's width, h uniform in [−1, 1] (midpoint rule, symmetric nodes).
glm::vec3 acrossFibre(const FibreParameters& fibre, const glm::vec3& wo, const glm::vec3& wi)
{
  constexpr int kSteps = 4000;
  glm::dvec3 sum(0.0);
  for (int i = 0; i < kSteps; ++i)
  {
    const double h = -1.0 + (i + 0.5) * 2.0 / kSteps;
    sum += glm::dvec3(HairBsdf(fibre, static_cast<float>(h)).evaluate(wo, wi));
  }
  return glm::vec3(sum / static_cast<double>(kSteps));
}

TEST(HairBsdf, ReciprocalAcrossTheFibreWithoutTilt)
{
  // The far-field model evaluates A_p and γt at θo, so it is reciprocal where swapping the
  // directions keeps |sin θ|: averaged over h, with no cuticle tilt, S(wo, wi) = S(wi, wo).
  hair::KeyedRandom random(5);
  for (int i = 0; i < 24; ++i)
  {
    FibreParameters fibre;
    fibre.longitudinalRoughness = 0.2f + 0.8f * random.uniform();
    fibre.azimuthalRoughness = 0.2f + 0.8f * random.uniform();
    fibre.cuticleTiltDegrees = 0.0f;
    fibre.absorption = hair::absorptionFromMelanin(0.3f + 7.7f * random.uniform(), 0.5f);
    const double sinTheta = 0.9 * random.symmetric();
    const glm::vec3 wo = direction(sinTheta, 2.0 * kPi * random.uniform());
    const glm::vec3 wi = direction(i % 2 == 0 ? -sinTheta : sinTheta, 2.0 * kPi * random.uniform());
    const glm::vec3 forward = acrossFibre(fibre, wo, wi);
    const glm::vec3 backward = acrossFibre(fibre, wi, wo);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(forward[c], backward[c], 1e-3f * std::max(forward[c], 1e-3f))
        << "pair " << i << " channel " << c;
    }
  }
}

TEST(HairBsdf, OneOffsetAloneIsNotReciprocal)
{
  // The check above must be able to fail: at one h, the azimuthal lobes are not symmetric.
  FibreParameters fibre;
  fibre.cuticleTiltDegrees = 0.0f;
  fibre.absorption = hair::absorptionFromMelanin(0.5f, 0.1f);
  const HairBsdf bsdf(fibre, 0.6f);
  const glm::vec3 wo = direction(0.3, 0.4);
  const glm::vec3 wi = direction(-0.3, 2.1);
  const float forward = static_cast<float>(mean(bsdf.evaluate(wo, wi)));
  const float backward = static_cast<float>(mean(bsdf.evaluate(wi, wo)));
  EXPECT_GT(std::abs(forward - backward), 0.05f * std::max(forward, backward));
}

TEST(HairBsdf, ReflectionPeaksAtTheTiltedMirrorAngle)
{
  // Dark hair: R dominates. Seen at θo, the R lobe's longitudinal peak is at θi = −θo + 2α
  // (the cuticle's scales tilt it towards the root), in the azimuth R leaves at (−2γo).
  for (const float tilt : { 0.0f, 3.0f, 6.0f })
  {
    FibreParameters fibre;
    fibre.longitudinalRoughness = 0.15f;
    fibre.azimuthalRoughness = 0.3f;
    fibre.cuticleTiltDegrees = tilt;
    fibre.absorption = hair::absorptionFromMelanin(8.0f, 0.0f);
    const HairBsdf bsdf(fibre, 0.0f);
    const double thetaO = 0.5;
    const glm::vec3 wo = direction(std::sin(thetaO), 0.0);
    double best = 0.0;
    double bestTheta = 0.0;
    for (int i = 0; i <= 3000; ++i)
    {
      const double theta = -0.5 * kPi + kPi * i / 3000.0;
      const double value = mean(bsdf.evaluate(wo, direction(std::sin(theta), 0.0)));
      if (value > best)
      {
        best = value;
        bestTheta = theta;
      }
    }
    const double expected = -thetaO + 2.0 * tilt * kPi / 180.0;
    // d'Eon's lobe peaks slightly off the mirror direction (Fig. 4 of d'Eon et al. 2011).
    EXPECT_NEAR(bestTheta, expected, 0.02) << "tilt " << tilt;
  }
}

TEST(HairBsdf, TransmissionLeavesThroughTheFarSide)
{
  // Blond hair seen at h = 0: TT leaves opposite wo (φ = π), and outweighs what comes back.
  FibreParameters fibre;
  fibre.longitudinalRoughness = 0.2f;
  fibre.azimuthalRoughness = 0.2f;
  fibre.cuticleTiltDegrees = 0.0f;
  fibre.absorption = hair::absorptionFromMelanin(0.2f, 0.1f);
  const HairBsdf bsdf(fibre, 0.0f);
  const glm::vec3 wo = direction(0.2, 0.0);
  const float through = static_cast<float>(mean(bsdf.evaluate(wo, direction(-0.2, kPi))));
  const float side = static_cast<float>(mean(bsdf.evaluate(wo, direction(-0.2, 0.5 * kPi))));
  EXPECT_GT(through, 5.0f * side);
}

TEST(HairBsdf, AbsorptionFromColourAndMelanin)
{
  // White scatters without loss; darker colours absorb more; a brown absorbs blue most.
  const glm::vec3 white = hair::absorptionFromColour(glm::vec3(1.0f), 0.3f);
  EXPECT_EQ(white, glm::vec3(0.0f));
  const glm::vec3 light = hair::absorptionFromColour(glm::vec3(0.5f), 0.3f);
  const glm::vec3 dark = hair::absorptionFromColour(glm::vec3(0.05f), 0.3f);
  EXPECT_GT(dark.x, light.x);
  const glm::vec3 brown = hair::absorptionFromColour(glm::vec3(0.35f, 0.15f, 0.05f), 0.3f);
  EXPECT_GT(brown.z, brown.y);
  EXPECT_GT(brown.y, brown.x);
  const glm::vec3 eu = hair::absorptionFromMelanin(2.0f, 0.0f);
  EXPECT_NEAR(eu.x, 2.0f * 0.419f, 1e-6f);
  EXPECT_GT(eu.z, eu.x);
  // A fibre from a darker colour reflects less of a uniform environment.
  FibreParameters a;
  a.absorption = light;
  FibreParameters b;
  b.absorption = dark;
  const glm::vec3 wo = direction(0.1, 0.0);
  const HairBsdf lightBsdf(a, 0.3f);
  const HairBsdf darkBsdf(b, 0.3f);
  const double lightEnergy = integrateSphere(
    lightBsdf, [&](const glm::vec3& wi) { return mean(lightBsdf.evaluate(wo, wi)); });
  const double darkEnergy =
    integrateSphere(darkBsdf, [&](const glm::vec3& wi) { return mean(darkBsdf.evaluate(wo, wi)); });
  EXPECT_LT(darkEnergy, lightEnergy);
  EXPECT_GT(darkEnergy, 0.02); // R alone reflects a few percent
}

TEST(HairBsdf, SrgbRoundTrip)
{
  for (float v = 0.0f; v <= 1.0f; v += 1.0f / 64.0f)
  {
    const glm::vec3 back = hair::srgbFromLinear(hair::linearFromSrgb(glm::vec3(v)));
    EXPECT_NEAR(back.x, v, 1e-5f);
  }
  EXPECT_NEAR(hair::linearFromSrgb(glm::vec3(0.5f)).x, 0.2140f, 1e-4f);
}

TEST(HairFrame, OffsetIsTheSineOfTheAngleToTheNormal)
{
  // Fibre along +x, seen from +y: a normal turned by −γ about x from +y is seen at h = sin γ.
  const glm::vec3 tangent(1, 0, 0);
  const glm::vec3 wo = glm::normalize(glm::vec3(0.3f, 1.0f, 0.0f));
  for (const float gamma : { -1.2f, -0.4f, 0.0f, 0.7f, 1.4f })
  {
    const glm::vec3 normal(0.0f, std::cos(-gamma), std::sin(-gamma));
    const hair::HairFrame frame = hair::HairFrame::at(tangent, normal, wo);
    EXPECT_NEAR(frame.h, std::sin(gamma), 1e-5f);
    const glm::vec3 local = frame.toLocal(wo);
    EXPECT_NEAR(local.z, 0.0f, 1e-6f);
    EXPECT_GT(local.y, 0.0f);
    EXPECT_NEAR(glm::length(frame.toWorld(local) - wo), 0.0f, 1e-6f);
  }
}
} // namespace
