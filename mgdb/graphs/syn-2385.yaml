id: syn-2385
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+t_pose+walk_r+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: t_pose
  left_arm_pose: walk_r
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18701026808449056, volume: 0.1131935147999405, height: 0.844857844857845}
- {id: 1, label: LEG_B, length: 0.24627801896511653, volume: 0.2469879518072289, height: 0.2683982683982684}
- {id: 2, label: BODY, length: 0.07462884350213596, volume: 0.16584857950319795, height: 0.6632034632034631}
- {id: 3, label: HEAD, length: 0.09814209463462294, volume: 0.1470325747434181, height: 0.894736842105263}
- {id: 4, label: LEG_A, length: 0.24627801896511653, volume: 0.21984233229213146,
  height: 0.2683982683982684}
- {id: 5, label: ARM_A, length: 0.14766275584851757, volume: 0.107095046854083, height: 0.6888311688311688}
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
