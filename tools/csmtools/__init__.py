"""csmtools: readers and analyses shared by the post-processing scripts of csm (tools/*).

Modules: curve (curve.csv), fields (fields.h5), band (shear-band geometry and zones),
course (the diagonal and corner of a band), convergence and convergence_table (the figures of
a run that the halving check compares, and its table), mohr (Mohr-Coulomb fit), ve (VE states
in HDF5), plotting (figures), summary (JSON output);
one module tool_<name> per script holds its argument parser and its run function, so that
`report` can call every tool in-process.
"""
