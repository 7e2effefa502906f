id: syn-2412
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l+knee_raised_r+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
  left_arm_pose: knee_raised_r
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.14480439253281038, volume: 0.10783869506116901,
  height: 0.6844362745098038}
- {id: 1, label: LEG_B, length: 0.23480902059971914, volume: 0.23893671650808035,
  height: 0.27260348583877997}
- {id: 2, label: UNLABELED, length: 0.019491906308777496, volume: 0.0058148315964355836,
  height: 0.7426470588235294}
- {id: 3, label: BODY, length: 0.08198110180794826, volume: 0.17874943362029905, height: 0.6169934640522876}
- {id: 4, label: HEAD, length: 0.09423664953065125, volume: 0.13155112520767256, height: 0.8823529411764707}
- {id: 5, label: ARM_A, length: 0.17794645612336274, volume: 0.10693248753964657,
  height: 0.795098039215686}
- {id: 6, label: LEG_A, length: 0.24673047309673077, volume: 0.23017671046669685,
  height: 0.2601626016260162}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
