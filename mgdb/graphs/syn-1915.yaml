id: syn-1915
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat+rest+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
  left_arm_pose: rest
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.25170064296282224, volume: 0.2615179760319574, height: 0.24726775956284155}
- {id: 1, label: ARM_B, length: 0.11566733577274388, volume: 0.10341766533510874,
  height: 0.6333045729076792}
- {id: 2, label: LOWBODY, length: 0.06489122593389661, volume: 0.12454505104305369,
  height: 0.58932324506095}
- {id: 3, label: BODY, length: 0.02358563877788256, volume: 0.02991566799822459, height: 0.7158469945355191}
- {id: 4, label: LEG_A, length: 0.2511127232733689, volume: 0.26213936972924984, height: 0.2468123861566485}
- {id: 5, label: HEAD_UPARM, length: 0.0884896263986008, volume: 0.14043497558810475,
  height: 0.8767076502732243}
- {id: 6, label: ARM_A, length: 0.1785441376105833, volume: 0.07758544163337772, height: 0.6672971836906262}
- {id: 7, label: UNLABELED, length: 0.02600866927010178, volume: 0.0004438526409232135,
  height: 0.5095628415300546}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [6, 7]
