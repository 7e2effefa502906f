id: syn-3688
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r+upper_arm_on_body_l+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.19059570702050221, volume: 0.11640652925056595,
  height: 0.6796598157335224}
- {id: 1, label: LEG_B, length: 0.2516531937162322, volume: 0.2476468485642798, height: 0.3976837582889698}
- {id: 2, label: UNLABELED, length: 0.012390182089706828, volume: 0.005361610866198022,
  height: 0.7590361445783133}
- {id: 3, label: HEAD_UPARM, length: 0.10276854337962392, volume: 0.16900988919337545,
  height: 0.8855421686746987}
- {id: 4, label: ARM_A, length: 0.09882503079045027, volume: 0.08983676873585131,
  height: 0.7193479801559177}
- {id: 5, label: LEG_A, length: 0.26080993212832904, volume: 0.22083879423328964,
  height: 0.26056224899598396}
- {id: 6, label: BODY, length: 0.08295741087515533, volume: 0.1508995591564399, height: 0.6561244979919679}
edges:
- [0, 2]
- [0, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 6]
- [5, 6]
