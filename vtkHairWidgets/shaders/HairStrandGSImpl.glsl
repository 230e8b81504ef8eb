//VTK::Picking::Impl
    hairColourGSOutput = hairColourVSOutput[i];
