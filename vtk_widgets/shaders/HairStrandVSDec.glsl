//VTK::PositionVC::Dec
// Follicle strands (vtkHairStrandActor): the per-point tangent and normalised arc length of
// vtkHairStrandSource, mapped to these attributes by the actor. The hair* uniforms are the
// actor's vertex custom uniforms, which VTK declares itself. Lines without normals are unlit
// for VTK, so it declares no MCVCMatrix here: we do.
in vec3 hairTangentMC;
in float hairParameterMC;
uniform mat4 MCVCMatrix;
out vec3 hairColourVSOutput;
// Fine tips fade to hairTipAlpha over the last 40 % of the strand (1: opaque).
out float hairAlphaVSOutput;

// Kajiya-Kay for one directional light @p L (unit, towards the light, view coordinates).
// A strand is a thin cylinder: its diffuse term is sin(T, L), and its specular term is
// sin(T, H)^shininess with H the half vector, the highlight of all the cylinder's normals.
// The highlight is half tinted by the hair's colour: in a dense groom a pure white one adds up
// over thousands of strands and greys dark hair.
vec3 hairKajiyaKay(vec3 T, vec3 V, vec3 L, vec3 colour, float intensity, float specularScale)
{
  float tl = dot(T, L);
  float sinTL = sqrt(max(0.0, 1.0 - tl * tl));
  vec3 H = normalize(L + V);
  float th = dot(T, H);
  float sinTH = sqrt(max(0.0, 1.0 - th * th));
  float specular = hairSpecular * specularScale * pow(sinTH, hairShininess);
  return intensity * (hairDiffuse * sinTL * colour + specular * mix(vec3(1.0), colour, 0.5));
}
