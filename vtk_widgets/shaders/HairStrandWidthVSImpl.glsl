  {
    // The node's world width in pixels at its own depth (clip w: the view depth in
    // perspective, 1 in parallel projection), never below the minimum; strands without a width
    // of their own (0) take the actor's uniform width. The geometry shader's quads are
    // property LineWidth (hairForcedWidth) wide: scale them to this node's width.
    vec4 hairClip = MCDCMatrix * vertexMC;
    float hairPixels = hairWidthMC > 0.0
      ? max(hairWidthMC * hairPixelsPerUnit / max(hairClip.w, 1e-30), hairMinimumWidth)
      : hairFallbackWidth;
    hairWidthVSOutput = hairPixels / hairForcedWidth;
  }
