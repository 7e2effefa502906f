id: syn-2368
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_l+arm_raised_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_l
  left_arm_pose: arm_raised_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1902685119863987, volume: 0.10611416108896744, height: 0.6838327091136078}
- {id: 1, label: LEG_B, length: 0.24185006885024535, volume: 0.23719636008122139,
  height: 0.24157303370786515}
- {id: 2, label: BODY, length: 0.07844757213051973, volume: 0.19613446642099727, height: 0.5730337078651685}
- {id: 3, label: UNLABELED, length: 0.015215074192833623, volume: 0.006467624276152517,
  height: 0.675405742821473}
- {id: 4, label: HEAD, length: 0.0722224738979225, volume: 0.11889899977438521, height: 0.7747815230961297}
- {id: 5, label: LEG_A, length: 0.24359541434809165, volume: 0.23779799954877043,
  height: 0.22830504422663153}
- {id: 6, label: ARM_A, length: 0.15840088459398857, volume: 0.09739038880950592,
  height: 0.8428257781221747}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
