id: syn-0232
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l+t_pose+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
  left_arm_pose: t_pose
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18809663582371067, volume: 0.09922578606414915,
  height: 0.7056410256410258}
- {id: 1, label: LEG_B, length: 0.24063191619872235, volume: 0.23668826038868698,
  height: 0.24858299595141695}
- {id: 2, label: BODY, length: 0.07991480828930862, volume: 0.20334966029388526, height: 0.6240384615384615}
- {id: 3, label: HEAD, length: 0.07925290205573804, volume: 0.11344604202875651, height: 0.8836538461538461}
- {id: 4, label: LEG_A, length: 0.2366161882432718, volume: 0.2403223258018644, height: 0.2575091575091575}
- {id: 5, label: ARM_A, length: 0.17548754938924854, volume: 0.1069679254226576, height: 0.8097902097902095}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
