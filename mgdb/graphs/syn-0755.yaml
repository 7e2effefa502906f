id: syn-0755
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r+reach_side_l+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
  left_arm_pose: reach_side_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.19242859575266652, volume: 0.1003475725978249, height: 0.690311418685121}
- {id: 1, label: LOWBODY, length: 0.07225248696361013, volume: 0.17804686624060997,
  height: 0.5823529411764706}
- {id: 2, label: BODY, length: 0.021132567882295998, volume: 0.024217961654894052,
  height: 0.6784313725490196}
- {id: 3, label: HEAD, length: 0.0780733388400268, volume: 0.11525955824644021, height: 0.7761689291101056}
- {id: 4, label: LEG_B, length: 0.21655034342657795, volume: 0.22513734723623727,
  height: 0.38702865761689303}
- {id: 5, label: LEG_A, length: 0.26054569281100637, volume: 0.277497477295661, height: 0.23721488595438175}
- {id: 6, label: ARM_A, length: 0.15901697432381626, volume: 0.07949321672833279,
  height: 0.8527903469079938}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
