id: syn-2725
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_C, length: 0.31546433065365126, volume: 0.20162534718650343,
  height: 0.8113493610569634}
- {id: 1, label: LEG_B, length: 0.24105101589747582, volume: 0.24071597572266226,
  height: 0.29638028050726467}
- {id: 2, label: LOWBODY, length: 0.053306100616594444, volume: 0.036930356959160575,
  height: 0.7067901234567902}
- {id: 3, label: HEAD, length: 0.059777042003349004, volume: 0.12118094846209237,
  height: 0.9188712522045857}
- {id: 4, label: BODY, length: 0.0379562865218684, volume: 0.060693344306141345, height: 0.766803840877915}
- {id: 5, label: LOWBODY, length: 0.045085090889411115, volume: 0.09114288653430717,
  height: 0.6596707818930041}
- {id: 6, label: LEG_A, length: 0.24736013341764995, volume: 0.2477111408291328, height: 0.2816555872111427}
edges:
- [0, 3]
- [0, 4]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
- [5, 6]
