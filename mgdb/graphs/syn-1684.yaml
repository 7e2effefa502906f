id: syn-1684
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l+head_on_shoulder_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.1825552008292234, volume: 0.10253013644191283, height: 0.900610287707062}
- {id: 1, label: LEG_B, length: 0.2674192900407629, volume: 0.256457808981322, height: 0.2742448330683625}
- {id: 2, label: BODY, length: 0.07246830035979367, volume: 0.18307060537819578, height: 0.7094594594594595}
- {id: 3, label: HEAD_UPARM, length: 0.25680405008780804, volume: 0.21857199629089943,
  height: 0.9536240786240785}
- {id: 4, label: LEG_A, length: 0.22075315868241205, volume: 0.23936945290766987,
  height: 0.49406723796967705}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
