id: syn-0733
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose+squat+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
  left_arm_pose: squat
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.1610575500509733, volume: 0.09222691473576075, height: 0.772300469483568}
- {id: 1, label: BODY, length: 0.009872711104845612, volume: 0.0194041776052962, height: 0.7746478873239436}
- {id: 2, label: HEAD, length: 0.08387324751890766, volume: 0.13320397214929805, height: 0.8943661971830986}
- {id: 3, label: LEG_B, length: 0.23747049201074383, volume: 0.25122702887798193,
  height: 0.2837878333832783}
- {id: 4, label: LOWBODY, length: 0.06093015605988252, volume: 0.16299509188448807,
  height: 0.676056338028169}
- {id: 5, label: ARM_A, length: 0.16085353730735974, volume: 0.0974774569113115, height: 0.8496138119036803}
- {id: 6, label: LEG_A, length: 0.24085827087236092, volume: 0.23947038009359664,
  height: 0.28348816302067714}
- {id: 7, label: UNLABELED, length: 0.016955778447584526, volume: 0.0012555644332838717,
  height: 0.8556338028169014}
- {id: 8, label: UNLABELED, length: 0.028128256627341912, volume: 0.002739413308982993,
  height: 0.8474178403755869}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
