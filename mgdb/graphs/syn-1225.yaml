id: syn-1225
topology: ARM+BODY_ARM+HEAD+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+kick_r+arm_on_body_l+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD, length: 0.09777661162580645, volume: 0.022398009065860813,
  height: 0.9377777777777777}
- {id: 1, label: ARM_A, length: 0.09921639403604411, volume: 0.08985867922851302,
  height: 0.8408888888888887}
- {id: 2, label: LOWARM_A, length: 0.09800811035683696, volume: 0.04488489912007822,
  height: 0.9766666666666666}
- {id: 3, label: LEG_B, length: 0.24666421736689081, volume: 0.23313483245933692,
  height: 0.40900900900900905}
- {id: 4, label: HEAD_UPARM, length: 0.09230003003980129, volume: 0.135010221313661,
  height: 0.8733333333333334}
- {id: 5, label: BODY_ARM, length: 0.09982235088015978, volume: 0.2288685450182206,
  height: 0.6666666666666666}
- {id: 6, label: LEG_A, length: 0.2662122856944605, volume: 0.2458448137943294, height: 0.268148148148148}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
