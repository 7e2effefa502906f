id: syn-2402
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+t_pose+knee_raised_l+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: t_pose
  left_arm_pose: knee_raised_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18430711480076345, volume: 0.11586144714103237,
  height: 0.844857844857845}
- {id: 1, label: LEG_B, length: 0.24271817574102897, volume: 0.24464647982568186,
  height: 0.2683982683982684}
- {id: 2, label: BODY, length: 0.06694973836431482, volume: 0.17386730783680215, height: 0.6632034632034631}
- {id: 3, label: HEAD, length: 0.09672349271452099, volume: 0.12833420993312794, height: 0.894736842105263}
- {id: 4, label: LEG_A, length: 0.24271817574102894, volume: 0.2332256367871365, height: 0.2683982683982684}
- {id: 5, label: ARM_A, length: 0.16658330263834284, volume: 0.10406491847621908,
  height: 0.765769944341373}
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
