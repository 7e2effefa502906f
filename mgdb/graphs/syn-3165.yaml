id: syn-3165
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r+walk_l+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
  left_arm_pose: walk_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.19287529895298594, volume: 0.09374760847937552,
  height: 0.8505372842722241}
- {id: 1, label: BODY, length: 0.07245575994872681, volume: 0.17349047218183208, height: 0.6867469879518072}
- {id: 2, label: UNLABELED, length: 0.016713540589069598, volume: 0.006964108058467896,
  height: 0.7951807228915664}
- {id: 3, label: LEG_B, length: 0.22375662701761506, volume: 0.24206015152674676,
  height: 0.4685699319015191}
- {id: 4, label: LEG_A, length: 0.25895541623523627, volume: 0.26012091528277337,
  height: 0.2737617135207496}
- {id: 5, label: HEAD, length: 0.07785332099500393, volume: 0.12259891329302824, height: 0.9036144578313253}
- {id: 6, label: ARM_A, length: 0.15739003626136225, volume: 0.10101783117777607,
  height: 0.7201710066070736}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
