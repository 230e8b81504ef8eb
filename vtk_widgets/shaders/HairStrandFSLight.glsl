  gl_FragData[0] = vec4(hairColourVSOutput, opacity * hairAlphaVSOutput);
