id: syn-2310
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.18927763427516409, volume: 0.1294759662106601, height: 0.7812500000000001}
- {id: 1, label: LEG_B, length: 0.23056877615867288, volume: 0.23151678253719069,
  height: 0.2807239057239057}
- {id: 2, label: BODY, length: 0.08745324642287367, volume: 0.1824773865590192, height: 0.6363636363636364}
- {id: 3, label: HEAD_UPARM, length: 0.2514303038446382, volume: 0.22845182028855499,
  height: 0.934917355371901}
- {id: 4, label: LEG_A, length: 0.24127003929865115, volume: 0.22807804440457502,
  height: 0.2738095238095238}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
