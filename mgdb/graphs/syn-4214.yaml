id: syn-4214
topology: ARM+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_A, length: 0.21843109084485, volume: 0.07032197224841709, height: 0.15416270971826526}
- {id: 1, label: HEAD, length: 0.07284886781611322, volume: 0.1053482419506938, height: 0.25878442545109215}
- {id: 2, label: BODY, length: 0.08192400527183756, volume: 0.1450895864205847, height: 0.3611111111111111}
- {id: 3, label: BODY_LEGS, length: 0.39442423737132515, volume: 0.4874040145493736,
  height: 0.6923076923076923}
- {id: 4, label: LEG_A, length: 0.23237179869587415, volume: 0.1918361848309309, height: 0.19871794871794868}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
