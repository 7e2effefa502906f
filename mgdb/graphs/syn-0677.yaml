id: syn-0677
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_r+arms_forward+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_r
  left_arm_pose: arms_forward
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.18698448013001734, volume: 0.10004526935264825,
  height: 0.9025210084033615}
- {id: 1, label: LEG_B, length: 0.23772017400506634, volume: 0.245246717971933, height: 0.2742857142857142}
- {id: 2, label: BODY, length: 0.08518146742541244, volume: 0.2249886826618379, height: 0.6865546218487395}
- {id: 3, label: HEAD, length: 0.10194542956763415, volume: 0.11588954277953825, height: 0.9400000000000003}
- {id: 4, label: LEG_A, length: 0.2285352277208734, volume: 0.22012222725215028, height: 0.28571428571428575}
- {id: 5, label: ARM_A, length: 0.15963322115099635, volume: 0.09370755998189226,
  height: 0.8705069124423962}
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
