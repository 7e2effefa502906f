id: syn-3560
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat+arms_forward+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
  left_arm_pose: arms_forward
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.22247683263200146, volume: 0.24473202015574902,
  height: 0.24745934959349591}
- {id: 1, label: ARM_B, length: 0.19405670958269616, volume: 0.1659413650939075, height: 0.5793010752688171}
- {id: 2, label: LOWBODY, length: 0.0540465177055709, volume: 0.07220568025652772,
  height: 0.5850694444444443}
- {id: 3, label: BODY, length: 0.026677909718634103, volume: 0.035329821346770506,
  height: 0.7041666666666666}
- {id: 4, label: LEG_A, length: 0.23446771385275078, volume: 0.25841731562070547,
  height: 0.24900793650793643}
- {id: 5, label: HEAD_UPARM, length: 0.08860645755572702, volume: 0.1483623453962437,
  height: 0.8743872549019607}
- {id: 6, label: ARM_A, length: 0.17966785895261964, volume: 0.0750114521300962, height: 0.7979473039215685}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
