id: syn-1456
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.2075436622173647, volume: 0.09859340081503877, height: 0.761100386100386}
- {id: 1, label: LEG_B, length: 0.2816503632470829, volume: 0.2232154594452478, height: 0.27634611355541583}
- {id: 2, label: BODY_ARM, length: 0.10746221729132985, volume: 0.26817405021690544,
  height: 0.6819319319319318}
- {id: 3, label: HEAD_UPARM, length: 0.09735672012294863, volume: 0.17155251741816746,
  height: 0.8986486486486486}
- {id: 4, label: LEG_A, length: 0.30598703712127384, volume: 0.23846457210464045,
  height: 0.2608778991757714}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
