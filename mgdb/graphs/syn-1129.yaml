id: syn-1129
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose+walk_l+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
  left_arm_pose: walk_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17147444045783455, volume: 0.10432918988426919,
  height: 0.8472395184723953}
- {id: 1, label: LEG_B, length: 0.24650396328781207, volume: 0.23737676810973, height: 0.2567004169148302}
- {id: 2, label: BODY, length: 0.07489421155290227, volume: 0.19897128161165883, height: 0.6652397260273972}
- {id: 3, label: HEAD, length: 0.08566059788980901, volume: 0.12293184740677239, height: 0.9024979854955679}
- {id: 4, label: LEG_A, length: 0.2433242665670834, volume: 0.2306900985855122, height: 0.2567004169148302}
- {id: 5, label: ARM_A, length: 0.1781425202445587, volume: 0.10570081440205743, height: 0.6738842244807778}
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
