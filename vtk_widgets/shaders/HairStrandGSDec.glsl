//VTK::Output::Dec
// Wide lines: VTK turns each segment into a quad here, and renames the fragment shader's
// ...VSOutput inputs to ...GSOutput; pass ours through or it arrives as zero (black).
in vec3 hairColourVSOutput[];
out vec3 hairColourGSOutput;
in float hairAlphaVSOutput[];
out float hairAlphaGSOutput;
