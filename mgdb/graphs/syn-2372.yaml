id: syn-2372
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose+walk_l+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
  left_arm_pose: walk_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18322371278152452, volume: 0.11297505938242282,
  height: 0.844857844857845}
- {id: 1, label: LEG_B, length: 0.24109502501356167, volume: 0.2416122327790974, height: 0.2683982683982684}
- {id: 2, label: BODY, length: 0.0666684288557627, volume: 0.17065023752969122, height: 0.6632034632034631}
- {id: 3, label: HEAD, length: 0.09545482554323756, volume: 0.12975059382422804, height: 0.894736842105263}
- {id: 4, label: LEG_A, length: 0.24109502501356164, volume: 0.2345605700712589, height: 0.2683982683982684}
- {id: 5, label: ARM_A, length: 0.17246298279235198, volume: 0.11045130641330167,
  height: 0.6774193548387096}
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
