//VTK::Light::Dec
// Follicle strands (vtkHairStrandActor): the colour the vertex shader shaded.
in vec3 hairColourVSOutput;
in float hairAlphaVSOutput;
