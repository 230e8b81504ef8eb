// Per-node widths (a thickness map, vtkHairStrandSource's "Width" array): the node's width in
// world units, and what the geometry shader multiplies VTK's lineWidthNVC by to draw it.
in float hairWidthMC;
out float hairWidthVSOutput;
