id: syn-4256
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_B, length: 0.13915962245267746, volume: 0.1025342642875614, height: 0.7229214340198322}
- {id: 1, label: LEG_B, length: 0.2518252770157743, volume: 0.2417895009050944, height: 0.27690058479532165}
- {id: 2, label: LOWBODY, length: 0.084239524947035, volume: 0.18567364882337728,
  height: 0.6584795321637427}
- {id: 3, label: BODY, length: 0.023758791912913378, volume: 0.02973881561934316,
  height: 0.781798245614035}
- {id: 4, label: LEG_A, length: 0.26841710921413675, volume: 0.22614429790535298,
  height: 0.2708810068649885}
- {id: 5, label: HEAD, length: 0.08992742505511388, volume: 0.12981639513835014, height: 0.9013157894736841}
- {id: 6, label: ARM_A, length: 0.1426722494023493, volume: 0.08430307732092061, height: 0.7294050343249426}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
