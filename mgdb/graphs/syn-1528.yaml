id: syn-1528
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_r+rest+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_r
  left_arm_pose: rest
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: LEG_B, length: 0.25160344785868544, volume: 0.24818499596665766,
  height: 0.2608778991757714}
- {id: 1, label: ARM_B, length: 0.20472656353576807, volume: 0.09975799946222103,
  height: 0.8819345661450924}
- {id: 2, label: LOWBODY, length: 0.08573942104876929, volume: 0.23406829792955094,
  height: 0.6819319319319318}
- {id: 3, label: BODY, length: 0.013557896467643422, volume: 0.012772250605001343,
  height: 0.8108108108108107}
- {id: 4, label: HEAD, length: 0.06988380023080594, volume: 0.10836246302769562, height: 0.9121621621621621}
- {id: 5, label: LEG_A, length: 0.22872154414171608, volume: 0.22344716321591823,
  height: 0.27634611355541583}
- {id: 6, label: ARM_A, length: 0.14576732671661177, volume: 0.07340682979295508,
  height: 0.7697072072072072}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
