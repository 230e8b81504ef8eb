//VTK::PositionVC::Impl
  // Shaded per vertex, not per fragment: segments are a few pixels long and the tangent is
  // per vertex anyway, so the image barely changes, but llvmpipe shades several times fewer
  // vertices than line fragments (the cost limit is 1.3 × VTK's plain lines).
  {
    // The strand's own colour (direct scalars), then the root-to-tip variation: roots darker,
    // tips lighter, blended along the normalised arc length.
    vec3 hairBase = scalarColor.rgb;
#ifdef HAIR_MARSCHNER
    // A fibre colour of the actor's own (melanin), else the strand's.
    if (hairMode == 2 && hairUseFibreColour == 1)
    {
      hairBase = pow(hairFibreColour, vec3(1.0 / 2.2));
    }
#endif
    float hairS = clamp(hairParameterMC, 0.0, 1.0);
    hairAlphaVSOutput = mix(1.0, hairTipAlpha, smoothstep(0.6, 1.0, hairS));
    vec3 hairRoot = hairBase * (1.0 - 0.6 * hairRootToTip);
    vec3 hairTip = mix(hairBase, vec3(1.0), 0.3 * hairRootToTip);
    vec3 hairColour = mix(hairRoot, hairTip, hairS);
    hairColourVSOutput = hairColour;
    if (hairMode == 1)
    {
      // A tangent transforms with the matrix itself, not with its inverse transpose as a
      // normal does (so this stays right under an actor's non-uniform scale).
      vec3 T = mat3(MCVCMatrix) * hairTangentMC;
      float tLength = length(T);
      // A strand collapsed to a point has no tangent: shade it as one seen side on.
      T = tLength > 0.0 ? T / tLength : vec3(1.0, 0.0, 0.0);
      vec3 V = hairParallel == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-(MCVCMatrix * vertexMC).xyz);
      vec3 hairResult = hairAmbient * hairColour;
      // The headlight sits at the camera: strands seen side on all meet its highlight, so it
      // contributes a fraction of its specular; the key light makes the visible highlights.
      hairResult += hairKajiyaKay(T, V, vec3(0.0, 0.0, 1.0), hairColour, hairHeadlight, 0.25);
      hairResult += hairKajiyaKay(T, V, hairKeyLight, hairColour, hairKeyIntensity, 1.0);
      hairColourVSOutput = clamp(hairResult, 0.0, 1.0);
    }
#ifdef HAIR_MARSCHNER
    // Marschner: the lobes of the headlight and of the key light, the key light through the
    // hair's own shadow, in linear colour (display colours in and out). Every strand seen side
    // on meets the headlight's R highlight, so it only greys: a quarter of it, as Kajiya-Kay's.
    if (hairMode == 2)
    {
      vec3 T = mat3(MCVCMatrix) * hairTangentMC;
      float tLength = length(T);
      T = tLength > 0.0 ? T / tLength : vec3(1.0, 0.0, 0.0);
      vec3 V = hairParallel == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-(MCVCMatrix * vertexMC).xyz);
      vec3 fibre = clamp(pow(hairColour, vec3(2.2)), vec3(1e-4), vec3(1.0));
      float shadow = mix(1.0, clamp(hairShadowMC, 0.0, 1.0), hairShadowStrength);
      vec3 lit = hairAmbient * fibre;
      lit += hairHeadlight * hairExposure * hairMarschner(T, V, V, fibre, 1.0, 0.25);
      lit += hairKeyIntensity * hairExposure * shadow * hairMarschner(T, V, hairKeyLight, fibre, shadow, 1.0);
      hairColourVSOutput = clamp(pow(lit, vec3(1.0 / 2.2)), 0.0, 1.0);
    }
#endif
  }
