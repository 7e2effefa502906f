id: syn-2806
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat+walk_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
  left_arm_pose: walk_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.11217376148703723, volume: 0.10153142402545745,
  height: 0.646875}
- {id: 1, label: LEG_B, length: 0.25729590789357, volume: 0.25367939538583933, height: 0.24592391304347816}
- {id: 2, label: LOWBODY, length: 0.07868785490693973, volume: 0.16388225934765316,
  height: 0.6015625}
- {id: 3, label: BODY, length: 0.015769744493500448, volume: 0.013723150357995227,
  height: 0.736111111111111}
- {id: 4, label: LEG_A, length: 0.26748378806794754, volume: 0.25238663484486873,
  height: 0.24456521739130432}
- {id: 5, label: HEAD_UPARM, length: 0.07897226176301392, volume: 0.13245823389021483,
  height: 0.8821614583333333}
- {id: 6, label: ARM_A, length: 0.18961668138799107, volume: 0.08233890214797138,
  height: 0.6152146464646464}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
