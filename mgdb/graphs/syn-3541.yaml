id: syn-3541
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat+arms_raised+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
  left_arm_pose: arms_raised
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16823692266061152, volume: 0.140163242330425, height: 0.4592261904761905}
- {id: 1, label: LEG_B, length: 0.13910460103373085, volume: 0.0884323107233324, height: 0.13392857142857145}
- {id: 2, label: LEG_A, length: 0.08766360414719206, volume: 0.15671263720799325,
  height: 0.3261904761904762}
- {id: 3, label: LOWBODY, length: 0.06253517326817463, volume: 0.12986208837602026,
  height: 0.4749999999999999}
- {id: 4, label: LEG_A, length: 0.23281790608793268, volume: 0.2548269068392907, height: 0.19920634920634916}
- {id: 5, label: BODY, length: 0.016871035319863475, volume: 0.016099071207430343,
  height: 0.575}
- {id: 6, label: HEAD, length: 0.08513481685403415, volume: 0.1272727272727273, height: 0.6995098039215687}
- {id: 7, label: ARM_A, length: 0.20763594062846055, volume: 0.08663101604278074,
  height: 0.799047619047619}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
