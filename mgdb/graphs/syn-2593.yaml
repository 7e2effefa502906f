id: syn-2593
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18619378525348, volume: 0.07326163347886273, height: 0.9111969111969112}
- {id: 1, label: BODY, length: 0.020491902999657446, volume: 0.023746139921201143,
  height: 0.7488095238095238}
- {id: 2, label: HEAD, length: 0.06678356345207044, volume: 0.10371632414013415, height: 0.8714285714285714}
- {id: 3, label: LEG_B, length: 0.2454814635608438, volume: 0.2685549994675753, height: 0.2987301587301588}
- {id: 4, label: LOWBODY, length: 0.0708006392250496, volume: 0.1884783303162602,
  height: 0.6149206349206349}
- {id: 5, label: LEG_A, length: 0.23131400384814524, volume: 0.25513789798743475,
  height: 0.24254658385093153}
- {id: 6, label: ARM_A, length: 0.17893464166075346, volume: 0.08710467468853156,
  height: 0.8641456582633054}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
