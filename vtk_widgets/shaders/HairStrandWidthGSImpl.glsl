    // VTK's quad below is lineWidthNVC wide at both ends: make each end its node's width, so a
    // segment becomes a trapezoid (the strand's taper). The macro is not expanded in itself.
#define lineWidthNVC (lineWidthNVC * hairWidthVSOutput[i])
