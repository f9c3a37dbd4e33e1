"""csmtools: readers and analyses shared by the post-processing scripts of csm (tools/*).

Modules: curve (curve.csv), fields (fields.h5), band (shear-band geometry and zones),
mohr (Mohr-Coulomb fit), ve (VE states in HDF5), plotting (figures), summary (JSON output);
one module tool_<name> per script holds its argument parser and its run function, so that
`report` can call every tool in-process.
"""
