id: syn-3218
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+knee_raised_r+kick_r+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: knee_raised_r
  left_arm_pose: kick_r
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.25525261232520197, volume: 0.2157301636307502, height: 0.4610068179695526}
- {id: 1, label: BODY_ARM, length: 0.10265180793538871, volume: 0.21248842235257795,
  height: 0.6867469879518073}
- {id: 2, label: LEG_A, length: 0.3296693739309676, volume: 0.29330040135844393, height: 0.2842799770510614}
- {id: 3, label: HEAD_UPARM, length: 0.10218383757333539, volume: 0.17960790367397345,
  height: 0.8973672467648371}
- {id: 4, label: ARM_A, length: 0.21024236823510623, volume: 0.09887310898425439,
  height: 0.8170328372312782}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
