id: syn-0315
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_r+squat+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_r
  left_arm_pose: squat
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.25311338726080196, volume: 0.20964195979899497,
  height: 0.45190802937281827}
- {id: 1, label: BODY_ARM, length: 0.09202006230982358, volume: 0.2129396984924623,
  height: 0.6894185626579993}
- {id: 2, label: LEG_A, length: 0.31585706761300675, volume: 0.30496231155778897,
  height: 0.2888302034428796}
- {id: 3, label: HEAD_UPARM, length: 0.11291415257440071, volume: 0.17854899497487436,
  height: 0.8873239436619719}
- {id: 4, label: ARM_A, length: 0.22609533024196699, volume: 0.0939070351758794, height: 0.8397887323943661}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
