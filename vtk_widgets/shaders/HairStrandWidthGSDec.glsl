in float hairWidthVSOutput[];
