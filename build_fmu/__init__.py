"""build_fmu: hull -> coefficients -> CasADi C code -> modelDescription.xml -> compile -> .fmu"""
