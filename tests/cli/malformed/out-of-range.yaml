# A friction coefficient outside [0, 10].
specimen: {width: 0.011, height: 0.022, nx: 1, ny: 2}
loading: {test: compression, confining_pressure: 7.0e6, final_axial_strain: 0.004}
contact:
  friction: 12
