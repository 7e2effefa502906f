id: syn-2162
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.20798280242569914, volume: 0.1213089802130898, height: 0.6618725868725869}
- {id: 1, label: BODY_ARM, length: 0.0846845526397285, volume: 0.1545662100456621,
  height: 0.6632882882882885}
- {id: 2, label: LEG_B, length: 0.26707137558408867, volume: 0.22207001522070013,
  height: 0.26556991774383065}
- {id: 3, label: LOWARM_A, length: 0.083481246213538, volume: 0.054642313546423134,
  height: 0.7331081081081081}
- {id: 4, label: HEAD_UPARM, length: 0.0995139905964069, volume: 0.18554033485540336,
  height: 0.891295707472178}
- {id: 5, label: LEG_A, length: 0.2572660325405388, volume: 0.26187214611872145, height: 0.29939939939939947}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
