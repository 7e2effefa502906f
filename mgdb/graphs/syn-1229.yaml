id: syn-1229
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.19955412902128322, volume: 0.1004742666432461, height: 0.8313253012048193}
- {id: 1, label: BODY, length: 0.014257821279434561, volume: 0.021517653258387493,
  height: 0.6492637215528781}
- {id: 2, label: LEG_B, length: 0.2585995589785595, volume: 0.24222729668013349, height: 0.22432587492828446}
- {id: 3, label: LOWBODY, length: 0.0835868198614504, volume: 0.16010890567363428,
  height: 0.5487664945496271}
- {id: 4, label: HEAD_UPARM, length: 0.09495272063699246, volume: 0.16520288073072192,
  height: 0.7590361445783133}
- {id: 5, label: LEG_A, length: 0.2537632141618778, volume: 0.2179870015808888, height: 0.23493975903614459}
- {id: 6, label: ARM_A, length: 0.09528573606040187, volume: 0.09248199543298788,
  height: 0.6125836680053548}
edges:
- [0, 1]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [3, 6]
