id: syn-4110
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 630
nodes:
- {id: 0, label: BODY_LEGS, length: 0.2510369593059654, volume: 0.10872131147540984,
  height: 0.12141350210970463}
- {id: 1, label: BODY_LEGS, length: 0.26589823445816063, volume: 0.5707540983606558,
  height: 0.5252205600306866}
- {id: 2, label: ARM_B, length: 0.19334934842226162, volume: 0.10963934426229509,
  height: 0.7221217600964436}
- {id: 3, label: HEAD, length: 0.09809406137329578, volume: 0.11318032786885247, height: 0.9045358649789029}
- {id: 4, label: ARM_A, length: 0.19162139644031642, volume: 0.09770491803278689,
  height: 0.9060478199718706}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
