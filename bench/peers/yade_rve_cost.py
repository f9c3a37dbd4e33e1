# Where YADE's FEMxDEM time goes, per Gauss point evaluation: the DEM step of its 400-disk RVE
# (0.yade.gz of prepareRVE.py, in the working folder) and the scene's round trip through a
# string, which msFEM2D/simDEM.py make about three times per evaluation (stringToScene in
# shear2D and getStressAndTangent2D, sceneToString in shear2D). One process, one thread.
# Run: yade -n -x yade_rve_cost.py   (prints one line starting with "yade_rve_cost")
import sys
import time

O.load('0.yade.gz')
O.cell.velGrad = Matrix3(0, 0, 0, 0, -1e-3 / (100 * O.dt), 0, 0, 0, 0)  # 1e-3 in 100 steps
steps = 1000
wall, cpu = time.time(), time.process_time()
O.run(steps, True)
wall, cpu = time.time() - wall, time.process_time() - cpu
trips = 20
scene = O.sceneToString()
trip_wall, trip_cpu = time.time(), time.process_time()
for _ in range(trips):
	O.stringToScene(scene)
	scene = O.sceneToString()
trip_wall, trip_cpu = (time.time() - trip_wall) / trips, (time.process_time() - trip_cpu) / trips
n = len(O.bodies)
print("yade_rve_cost bodies %d dem_ns_wall %.1f dem_ns_cpu %.1f "
      "trip_ms_wall %.2f trip_ms_cpu %.2f scene_bytes %d" %
      (n, 1e9 * wall / steps / n, 1e9 * cpu / steps / n, 1e3 * trip_wall, 1e3 * trip_cpu, len(scene)))
sys.exit(0)
