id: syn-2502
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_r+hands_on_head+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_head
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1660562963626524, volume: 0.1101590242396171, height: 0.8265822784810128}
- {id: 1, label: LEG_B, length: 0.20793123727394003, volume: 0.23807318202871697,
  height: 0.4620253164556961}
- {id: 2, label: HEAD, length: 0.08292132960411741, volume: 0.07696464412536669, height: 0.8670886075949366}
- {id: 3, label: ARM_A, length: 0.18945538804525067, volume: 0.14381658175081055,
  height: 0.9221891288160835}
- {id: 4, label: LOWBODY, length: 0.06704783216878628, volume: 0.14543770264011113,
  height: 0.658227848101266}
- {id: 5, label: BODY, length: 0.012112261131112832, volume: 0.013432144511347844,
  height: 0.7594936708860759}
- {id: 6, label: LEG_A, length: 0.2382295707595741, volume: 0.2549019607843137, height: 0.27294303797468356}
- {id: 7, label: HEAD, length: 0.03624608465456644, volume: 0.017214759919715914,
  height: 0.9414556962025317}
edges:
- [0, 4]
- [0, 5]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 7]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
