# loading.confining_pressure is required.
specimen: {width: 0.011, height: 0.022, nx: 1, ny: 2}
loading:
  test: compression
  final_axial_strain: 0.004
