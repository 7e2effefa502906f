id: syn-2344
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+t_pose+arms_raised+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: t_pose
  left_arm_pose: arms_raised
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.026156223504257087, volume: 0.0014422347047214211,
  height: 0.8203703703703703}
- {id: 1, label: ARM_B, length: 0.16311146771613372, volume: 0.10634583270077426,
  height: 0.7636798088410992}
- {id: 2, label: UNLABELED, length: 0.02051784069102062, volume: 0.0008349779869439805,
  height: 0.8311111111111111}
- {id: 3, label: LEG_B, length: 0.22878668042620098, volume: 0.24616669196902993,
  height: 0.22962962962962966}
- {id: 4, label: LOWBODY, length: 0.06190958435156281, volume: 0.1712463944132382,
  height: 0.5671604938271605}
- {id: 5, label: BODY, length: 0.018794609377454818, volume: 0.021861241839987857,
  height: 0.6712962962962963}
- {id: 6, label: HEAD, length: 0.07788552343257647, volume: 0.12221041445270989, height: 0.777124183006536}
- {id: 7, label: LEG_A, length: 0.22878668042620098, volume: 0.23485653560042508,
  height: 0.22962962962962966}
- {id: 8, label: ARM_A, length: 0.1740513900745927, volume: 0.09503567633216943, height: 0.8535353535353535}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
