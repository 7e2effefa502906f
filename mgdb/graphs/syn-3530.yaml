id: syn-3530
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+knee_raised_r+a_pose+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: knee_raised_r
  left_arm_pose: a_pose
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2633326371072267, volume: 0.22306591149561214, height: 0.45469683612498774}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.11742077452810504, volume: 0.1980456836995083,
  height: 0.8855421686746987}
- {id: 2, label: BODY_ARM, length: 0.10376005260551395, volume: 0.18870977780543974,
  height: 0.6802208835341366}
- {id: 3, label: LEG_A, length: 0.323988910594437, volume: 0.2821933154913799, height: 0.2725517454433117}
- {id: 4, label: ARM_A, length: 0.19149762516471733, volume: 0.10798531150806, height: 0.7577452667814112}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
