id: syn-2389
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_r+walk_r+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_r
  left_arm_pose: walk_r
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.18019095795111878, volume: 0.10414492321455196,
  height: 0.8399646330680814}
- {id: 1, label: LEG_B, length: 0.223669054714654, volume: 0.22789622782167884, height: 0.4682692307692307}
- {id: 2, label: BODY, length: 0.08013068852169043, volume: 0.14223945131951693, height: 0.6675213675213676}
- {id: 3, label: HEAD_UPARM, length: 0.10232291515401276, volume: 0.1585656776502162,
  height: 0.8903133903133903}
- {id: 4, label: LEG_A, length: 0.26441065761392757, volume: 0.25130460712688235,
  height: 0.2764423076923077}
- {id: 5, label: ARM_A, length: 0.1492757260445964, volume: 0.11584911286715371, height: 0.6817168338907469}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
