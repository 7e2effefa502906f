id: syn-0827
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l+head_on_shoulder_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.17879800073646976, volume: 0.11116031886625331,
  height: 0.8356997971602435}
- {id: 1, label: LEG_B, length: 0.28853836024065616, volume: 0.25918954827280777,
  height: 0.23186274509803928}
- {id: 2, label: BODY, length: 0.08421197260891762, volume: 0.17736935341009744, height: 0.5941176470588235}
- {id: 3, label: HEAD_UPARM, length: 0.21129778649417516, volume: 0.21479185119574845,
  height: 0.7928104575163397}
- {id: 4, label: LEG_A, length: 0.23715387991978132, volume: 0.237488928255093, height: 0.3897058823529412}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
