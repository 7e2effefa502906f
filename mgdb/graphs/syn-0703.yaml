id: syn-0703
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l+walk_r+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
  left_arm_pose: walk_r
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17765690093785438, volume: 0.10460855080510828,
  height: 0.7378472222222222}
- {id: 1, label: BODY, length: 0.08423708480432716, volume: 0.18312048861743477, height: 0.6260416666666666}
- {id: 2, label: HEAD, length: 0.09456237680842702, volume: 0.12981676846196558, height: 0.8818359374999999}
- {id: 3, label: LEG_B, length: 0.2405453771036771, volume: 0.25197112715158243, height: 0.2574013157894736}
- {id: 4, label: ARM_A, length: 0.16048886891117195, volume: 0.10438645197112716,
  height: 0.6531250000000001}
- {id: 5, label: LEG_A, length: 0.24250939143454234, volume: 0.22609661299278183,
  height: 0.2576219512195121}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
