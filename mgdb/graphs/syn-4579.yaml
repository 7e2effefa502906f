id: syn-4579
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 735
nodes:
- {id: 0, label: ARM_A, length: 0.17145078160797078, volume: 0.09462764611621827,
  height: 0.8161904761904761}
- {id: 1, label: BODY, length: 0.016355417759396043, volume: 0.010204942228219617,
  height: 0.7985185185185185}
- {id: 2, label: HEAD, length: 0.08676680325315941, volume: 0.11697731297967447, height: 0.9066666666666666}
- {id: 3, label: LEG_A, length: 0.2139165230897788, volume: 0.16032723285822723, height: 0.2217543859649123}
- {id: 4, label: BODY_LEGS, length: 0.12543661479113177, volume: 0.340052289786624,
  height: 0.6203703703703703}
- {id: 5, label: ARM_B, length: 0.172497298732191, volume: 0.12136290798684321, height: 0.8852777777777777}
- {id: 6, label: LEG_B, length: 0.2135765607663721, volume: 0.15644766804419333, height: 0.227027027027027}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
