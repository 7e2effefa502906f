id: syn-1630
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_l+arm_on_body_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.04598859965045879, volume: 0.004735595895816891,
  height: 0.7432432432432432}
- {id: 1, label: ARM_A, length: 0.20239622995236375, volume: 0.09497500657721653,
  height: 0.8163006756756757}
- {id: 2, label: LEG_B, length: 0.26713482582109005, volume: 0.22336227308603, height: 0.27634611355541583}
- {id: 3, label: BODY_ARM, length: 0.10192389020029023, volume: 0.2661141804788214,
  height: 0.6819319319319318}
- {id: 4, label: HEAD_UPARM, length: 0.0923392044402977, volume: 0.171928439884241,
  height: 0.8986486486486486}
- {id: 5, label: LEG_A, length: 0.29021724993549947, volume: 0.23888450407787426,
  height: 0.2608778991757714}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
