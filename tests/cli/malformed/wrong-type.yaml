# A float where the number of grains (an integer) is expected.
specimen: {width: 0.011, height: 0.022, nx: 1, ny: 2}
loading: {test: compression, confining_pressure: 7.0e6, final_axial_strain: 0.004}
grains:
  count: 60.5
