id: syn-2917
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.23562735554834835, volume: 0.25846452447703255,
  height: 0.29638028050726467}
- {id: 1, label: ARM_B, length: 0.20104316946887651, volume: 0.09715333189562217,
  height: 0.9098765432098765}
- {id: 2, label: BODY, length: 0.07045689804983472, volume: 0.17770109984904034, height: 0.7039457758412008}
- {id: 3, label: LOWBODY, length: 0.018995333586393624, volume: 0.02480051757601898,
  height: 0.5751028806584363}
- {id: 4, label: HEAD, length: 0.06726544824584973, volume: 0.1085831356480483, height: 0.9127572016460906}
- {id: 5, label: LEG_A, length: 0.22279918401098198, volume: 0.19926676730644813,
  height: 0.2632905013857395}
- {id: 6, label: ARM_A, length: 0.18381261108971506, volume: 0.13403062324778953,
  height: 0.7390260631001371}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
