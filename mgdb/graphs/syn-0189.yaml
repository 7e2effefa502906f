id: syn-0189
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
nodes:
- {id: 0, label: LOWBODY, length: 0.08753788802802313, volume: 0.18824439288476408,
  height: 0.6388888888888888}
- {id: 1, label: ARM_B, length: 0.1699175145662642, volume: 0.09822119102861561, height: 0.7428774928774929}
- {id: 2, label: LEG_B, length: 0.25689998494360317, volume: 0.2156225831399845, height: 0.26422764227642276}
- {id: 3, label: BODY, length: 0.021391387098483972, volume: 0.017324052590873933,
  height: 0.7592592592592592}
- {id: 4, label: LEG_A, length: 0.26916409216189463, volume: 0.2442382057231245, height: 0.25966183574879215}
- {id: 5, label: HEAD_UPARM, length: 0.08555341315630015, volume: 0.1498839907192575,
  height: 0.8955439814814815}
- {id: 6, label: ARM_A, length: 0.10953572004543086, volume: 0.08646558391337973,
  height: 0.7039473684210527}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 5]
- [3, 6]
