id: syn-2073
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r+hands_on_hips+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_hips
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.18130221065699573, volume: 0.11346561356193413,
  height: 0.7804014167650531}
- {id: 1, label: LEG_B, length: 0.22550531933282505, volume: 0.24320940088614912,
  height: 0.45351239669421484}
- {id: 2, label: BODY, length: 0.07818748941373396, volume: 0.15594297823155462, height: 0.6878787878787878}
- {id: 3, label: HEAD, length: 0.07366296283183625, volume: 0.1164515507609324, height: 0.9017857142857142}
- {id: 4, label: ARM_A, length: 0.1952952946902057, volume: 0.1562319398959738, height: 0.7351031321619557}
- {id: 5, label: LEG_A, length: 0.24604672307440334, volume: 0.21469851666345602,
  height: 0.25139146567717996}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
