id: syn-0283
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.19657116475582995, volume: 0.1015625, height: 0.8455988455988457}
- {id: 1, label: BODY, length: 0.07691507388687738, volume: 0.175625, height: 0.5960317460317459}
- {id: 2, label: LEG_B, length: 0.26775340540602716, volume: 0.29078125, height: 0.23961499493414384}
- {id: 3, label: HEAD, length: 0.08353670457725702, volume: 0.11703124999999999, height: 0.784920634920635}
- {id: 4, label: LEG_A, length: 0.22497332405400441, volume: 0.22015625, height: 0.3824786324786326}
- {id: 5, label: ARM_A, length: 0.15025032732000412, volume: 0.09484375, height: 0.6101190476190477}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
