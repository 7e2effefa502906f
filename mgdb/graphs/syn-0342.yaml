id: syn-0342
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_r+arm_on_body_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.22652307962839657, volume: 0.0930087390761548, height: 0.8609708193041528}
- {id: 1, label: LEG_B, length: 0.2903251646661322, volume: 0.2517166042446941, height: 0.25966183574879215}
- {id: 2, label: BODY_ARM, length: 0.11144274784348668, volume: 0.2713795255930087,
  height: 0.6533224400871459}
- {id: 3, label: HEAD_UPARM, length: 0.10154440329867748, volume: 0.16931960049937578,
  height: 0.8886165577342048}
- {id: 4, label: LEG_A, length: 0.2701646045633072, volume: 0.2145755305867665, height: 0.27083333333333337}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
