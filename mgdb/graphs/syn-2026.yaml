id: syn-2026
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+kick_r+arm_on_body_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.19234731534700364, volume: 0.11485335856196782,
  height: 0.7088744588744588}
- {id: 1, label: LEG_B, length: 0.29363904260882057, volume: 0.2574266792809839, height: 0.4043088694251485}
- {id: 2, label: BODY_ARM, length: 0.10423958182317357, volume: 0.22715231788079468,
  height: 0.6753246753246753}
- {id: 3, label: HEAD_UPARM, length: 0.10836587721983171, volume: 0.17795648060548722,
  height: 0.8955946014769544}
- {id: 4, label: LEG_A, length: 0.3014081830011705, volume: 0.2226111636707663, height: 0.25117059810937364}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
