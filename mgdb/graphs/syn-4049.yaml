id: syn-4049
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1740
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1740
nodes:
- {id: 0, label: LEG_B, length: 0.19561490614371926, volume: 0.1402106792589902, height: 0.12339077044959398}
- {id: 1, label: ARM_B, length: 0.1844323273140631, volume: 0.09528998668119629, height: 0.7390128465179175}
- {id: 2, label: BODY_LEGS, length: 0.15385196085039413, volume: 0.41494127618355736,
  height: 0.34035342532074553}
- {id: 3, label: HEAD, length: 0.08735470687118838, volume: 0.10667150986802278, height: 0.7536764705882353}
- {id: 4, label: LEG_A, length: 0.20161843064130602, volume: 0.16103644509020465,
  height: 0.1577964519140989}
- {id: 5, label: ARM_A, length: 0.1771276681793291, volume: 0.08185010291802881, height: 0.7780112044817927}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
