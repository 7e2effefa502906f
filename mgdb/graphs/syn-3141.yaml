id: syn-3141
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+t_pose+arms_raised+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: t_pose
  left_arm_pose: arms_raised
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.026231140287988366, volume: 0.0012138684470070556,
  height: 0.823024054982818}
- {id: 1, label: ARM_B, length: 0.166684635336254, volume: 0.09490933920036417, height: 0.7613245860668542}
- {id: 2, label: UNLABELED, length: 0.018998322690456843, volume: 0.0007586677793794098,
  height: 0.8329896907216494}
- {id: 3, label: LEG_B, length: 0.2273065750915907, volume: 0.2502086336393293, height: 0.228749270569928}
- {id: 4, label: BODY, length: 0.0776648140111589, volume: 0.1934602837417495, height: 0.5778621812262617}
- {id: 5, label: HEAD, length: 0.07637015205999291, volume: 0.11516576890979441, height: 0.777205040091638}
- {id: 6, label: LEG_A, length: 0.2273065750915907, volume: 0.24042181928533496, height: 0.22855475588406923}
- {id: 7, label: ARM_A, length: 0.17943778543096767, volume: 0.1038616189970412, height: 0.8396334478808706}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
