// Marschner shading (vtkHairStrandActor's Marschner mode): the key light's transmittance through
// the hair in front of each node, from the actor's opacity shadow ("ShadowTransmittance").
#define HAIR_MARSCHNER 1
in float hairShadowMC;

// Marschner et al. 2003's three lobes of a fibre, R (reflection), TT (transmission) and TRT
// (internal reflection), with the real-time forms of Karis 2016 ("Physically Based Hair Shading
// in Unreal"): longitudinal Gaussians shifted by the cuticle tilt α (R by −2α, TT by α, TRT by
// 4α, as Chiang et al. 2016) with Chiang's widths from the longitudinal roughness, fitted
// azimuthal terms, Schlick's Fresnel for index η, and the fibre's colour C (linear) as its
// absorption along each path. L and V unit, towards the light and the eye; T the unit tangent;
// weightR scales the R lobe.
float hairGaussian(float width, float x)
{
  return exp(-0.5 * x * x / (width * width)) / (2.5066283 * width);
}

float hairFresnel(float cosTheta)
{
  float f0 = (1.0 - hairEta) / (1.0 + hairEta);
  f0 *= f0;
  return f0 + (1.0 - f0) * pow(1.0 - clamp(cosTheta, 0.0, 1.0), 5.0);
}

vec3 hairMarschner(vec3 T, vec3 V, vec3 L, vec3 C, float shadow, float weightR)
{
  float sinI = clamp(dot(L, T), -1.0, 1.0);
  float sinO = clamp(dot(V, T), -1.0, 1.0);
  vec3 Lp = L - sinI * T;
  vec3 Vp = V - sinO * T;
  float cosPhi = dot(Lp, Vp) * inversesqrt(dot(Lp, Lp) * dot(Vp, Vp) + 1e-4);
  float cosHalfPhi = sqrt(clamp(0.5 + 0.5 * cosPhi, 0.0, 1.0));
  float cosThetaD = cos(0.5 * abs(asin(sinO) - asin(sinI)));
  float sum = sinI + sinO;
  // R
  vec3 S = vec3(weightR * hairGaussian(hairLobeWidth, sum + 2.0 * hairTilt) * 0.25 * cosHalfPhi *
    hairFresnel(sqrt(clamp(0.5 + 0.5 * dot(V, L), 0.0, 1.0))));
  // TT: through the fibre, towards the back light
  float a = 1.0 / (1.19 / cosThetaD + 0.36 * cosThetaD);
  float h = cosHalfPhi * (1.0 + a * (0.6 - 0.8 * cosPhi));
  float f = hairFresnel(cosThetaD * sqrt(clamp(1.0 - h * h, 0.0, 1.0)));
  vec3 Tp = pow(C, vec3(0.5 * sqrt(clamp(1.0 - h * h * a * a, 0.0, 1.0)) / cosThetaD));
  S += hairGaussian(0.5 * hairLobeWidth, sum - hairTilt) * exp(-3.65 * cosPhi - 3.98) *
    (1.0 - f) * (1.0 - f) * Tp;
  // TRT: the coloured secondary highlight
  f = hairFresnel(0.5 * cosThetaD);
  Tp = pow(C, vec3(0.8 / cosThetaD));
  S += hairGaussian(2.0 * hairLobeWidth, sum - 4.0 * hairTilt) * exp(17.0 * cosPhi - 16.78) *
    (1.0 - f) * (1.0 - f) * f * Tp;
  // Light scattered many times inside the hair (Karis's approximation): soft, wrapped, tinted
  // deeper in shadow.
  float kajiya = sqrt(max(0.0, 1.0 - sinI * sinI));
  vec3 facing = normalize(V - sinO * T + vec3(1e-6));
  float wrapped = clamp((dot(facing, L) + 1.0) / 4.0, 0.0, 1.0);
  float luma = max(dot(C, vec3(0.2126, 0.7152, 0.0722)), 1e-4);
  vec3 tint = pow(C / luma, vec3(1.0 - shadow));
  S += C * (0.31830989 * mix(wrapped, kajiya, 0.33)) * tint;
  return S;
}
