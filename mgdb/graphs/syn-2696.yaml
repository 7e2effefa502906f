id: syn-2696
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19918857466352594, volume: 0.09520302966547442,
  height: 0.8473557692307693}
- {id: 1, label: LEG_B, length: 0.22657247413015671, volume: 0.2676204502419524, height: 0.24558423913043476}
- {id: 2, label: BODY, length: 0.060923371195550365, volume: 0.16905112560488111,
  height: 0.5947916666666667}
- {id: 3, label: HEAD, length: 0.07858317509973356, volume: 0.11876709446665264, height: 0.8663194444444445}
- {id: 4, label: LEG_A, length: 0.23516668066258226, volume: 0.25573322112350094,
  height: 0.24524456521739127}
- {id: 5, label: ARM_A, length: 0.19956572424845115, volume: 0.09362507889753839,
  height: 0.8469551282051282}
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
