id: syn-4434
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2910
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2910
nodes:
- {id: 0, label: LOWBODY, length: 0.08735329717819679, volume: 0.2007763351626288,
  height: 0.6621621621621622}
- {id: 1, label: LEG_B, length: 0.26618472879632343, volume: 0.2329005487886494, height: 0.2588588588588588}
- {id: 2, label: ARM_B, length: 0.1711310087529117, volume: 0.09289251773524293, height: 0.8634669151910532}
- {id: 3, label: LEG_A, length: 0.25192677082324033, volume: 0.23049123276669786,
  height: 0.2585585585585585}
- {id: 4, label: BODY, length: 0.020394063862786905, volume: 0.014054343461384016,
  height: 0.7905405405405405}
- {id: 5, label: HEAD, length: 0.08534535876409909, volume: 0.12421362602061302, height: 0.9054054054054054}
- {id: 6, label: ARM_A, length: 0.11766477182244181, volume: 0.10467139606478382,
  height: 0.7665165165165164}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
