id: syn-0786
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l+upper_arm_on_body_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.17523333459447815, volume: 0.09478357380688125,
  height: 0.8104938271604936}
- {id: 1, label: LEG_B, length: 0.26573710710645193, volume: 0.23773584905660378,
  height: 0.27789069557362245}
- {id: 2, label: BODY, length: 0.023988265973354055, volume: 0.024084350721420646,
  height: 0.7731481481481481}
- {id: 3, label: HEAD_UPARM, length: 0.08685327510522264, volume: 0.15083240843507215,
  height: 0.9024691358024692}
- {id: 4, label: LOWBODY, length: 0.08397529948653791, volume: 0.16947835738068814,
  height: 0.6590608465608466}
- {id: 5, label: ARM_A, length: 0.0942536919375969, volume: 0.0921198668146504, height: 0.7181372549019607}
- {id: 6, label: LEG_A, length: 0.2699590257963584, volume: 0.2309655937846837, height: 0.260837542087542}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
