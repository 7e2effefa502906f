id: syn-3532
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+lunge_l+a_pose+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: lunge_l
  left_arm_pose: a_pose
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWBODY, length: 0.05035133831757854, volume: 0.038871586008624816,
  height: 0.7253333333333333}
- {id: 1, label: ARM_B, length: 0.17039411433740498, volume: 0.13140872065165307,
  height: 0.6899047619047619}
- {id: 2, label: BODY, length: 0.019110965088213663, volume: 0.012877335888835651,
  height: 0.7566666666666665}
- {id: 3, label: LEG_B, length: 0.2228886941801184, volume: 0.20669621466219454, height: 0.2506060606060606}
- {id: 4, label: UNLABELED, length: 0.008947984506577971, volume: 0.004551988500239579,
  height: 0.5111111111111111}
- {id: 5, label: LOWBODY, length: 0.07425560339497864, volume: 0.13182798275035937,
  height: 0.6274509803921569}
- {id: 6, label: HEAD, length: 0.0848092634195828, volume: 0.12170579779587926, height: 0.8792982456140349}
- {id: 7, label: LEG_A, length: 0.22036304394256004, volume: 0.24053665548634404,
  height: 0.2763888888888889}
- {id: 8, label: ARM_A, length: 0.14887899281298517, volume: 0.11152371825586968,
  height: 0.7255172413793104}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [2, 8]
- [3, 4]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
