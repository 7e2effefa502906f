id: syn-1631
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_r+arm_on_body_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.2324033797725415, volume: 0.09158481550305282, height: 0.886136136136136}
- {id: 1, label: LEG_B, length: 0.2982164312378754, volume: 0.2447571011414919, height: 0.2608778991757714}
- {id: 2, label: BODY_ARM, length: 0.10527841280295204, volume: 0.2707724980090257,
  height: 0.6824324324324325}
- {id: 3, label: HEAD_UPARM, length: 0.09300542815390914, volume: 0.16989646933899655,
  height: 0.905105105105105}
- {id: 4, label: LEG_A, length: 0.271096348032722, volume: 0.22298911600743296, height: 0.27634611355541583}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
