id: syn-4148
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 480
nodes:
- {id: 0, label: ARM_B, length: 0.20480994673085243, volume: 0.10308848080133558,
  height: 0.7514500802172035}
- {id: 1, label: LOWBODY, length: 0.07886637793569462, volume: 0.18892598775737343,
  height: 0.617047184170472}
- {id: 2, label: LEG_B, length: 0.2331698050366967, volume: 0.24540901502504178, height: 0.24880535202293724}
- {id: 3, label: BODY, length: 0.014347727401482296, volume: 0.021007234279354484,
  height: 0.7382039573820394}
- {id: 4, label: HEAD, length: 0.08281130434464574, volume: 0.12562604340567615, height: 0.8561643835616438}
- {id: 5, label: LEG_A, length: 0.22172462724353295, volume: 0.2334446299387869, height: 0.2711626273270108}
- {id: 6, label: ARM_A, length: 0.1642702113070953, volume: 0.08249860879243184, height: 0.8914256722475901}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
