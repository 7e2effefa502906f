id: syn-4257
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 600
nodes:
- {id: 0, label: ARM_B, length: 0.17878401052774492, volume: 0.10999106801071838,
  height: 0.6923421406180026}
- {id: 1, label: BODY_LEGS, length: 0.15213302539314144, volume: 0.38369273956871247,
  height: 0.623030303030303}
- {id: 2, label: BODY, length: 0.02263489880891496, volume: 0.016205180553783335,
  height: 0.8008658008658008}
- {id: 3, label: HEAD, length: 0.07756449714508815, volume: 0.11037386755135892, height: 0.9152752009894864}
- {id: 4, label: ARM_A, length: 0.14672821306448805, volume: 0.08919229296924842,
  height: 0.7592697157914549}
- {id: 5, label: LEG_B, length: 0.19839538854327043, volume: 0.14954702054357535,
  height: 0.2379715522572666}
- {id: 6, label: LEG_A, length: 0.22375996651735208, volume: 0.140997830802603, height: 0.2279162279162279}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
