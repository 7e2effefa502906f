id: syn-2658
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1775374142245484, volume: 0.09729263294143028, height: 0.8112359550561797}
- {id: 1, label: LEG_B, length: 0.24955746999246203, volume: 0.24441807787725167,
  height: 0.22056668295065945}
- {id: 2, label: BODY, length: 0.07902512582685656, volume: 0.1962032143242369, height: 0.5399867812293456}
- {id: 3, label: HEAD, length: 0.07742268162384454, volume: 0.11304066443749328, height: 0.7409120951751486}
- {id: 4, label: LEG_A, length: 0.22942518479836194, volume: 0.25272354654298357,
  height: 0.2357159933062396}
- {id: 5, label: ARM_A, length: 0.18703212353392654, volume: 0.09632186387660448,
  height: 0.8155430711610485}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
