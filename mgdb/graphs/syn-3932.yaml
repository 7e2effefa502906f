id: syn-3932
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2850
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2850
nodes:
- {id: 0, label: LEG_B, length: 0.234332174828681, volume: 0.24042553191489366, height: 0.35000000000000003}
- {id: 1, label: LEG_A, length: 0.2431283332043593, volume: 0.2386733416770964, height: 0.3350559862187769}
- {id: 2, label: BODY, length: 0.08396945895827083, volume: 0.193116395494368, height: 0.7849002849002851}
- {id: 3, label: ARM_B, length: 0.1529910507769325, volume: 0.09687108886107636, height: 0.7321937321937323}
- {id: 4, label: ARM_A, length: 0.18849439325423903, volume: 0.09637046307884857,
  height: 0.6820987654320988}
- {id: 5, label: HEAD, length: 0.09708458897751736, volume: 0.13454317897371718, height: 0.9236111111111113}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
