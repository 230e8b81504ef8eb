//VTK::Picking::Impl
    hairColourGSOutput = hairColourVSOutput[i];
    hairAlphaGSOutput = hairAlphaVSOutput[i];
