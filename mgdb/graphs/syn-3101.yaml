id: syn-3101
topology: ARM*2+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.22445733837395923, volume: 0.10455918308643751,
  height: 0.6502262443438914}
- {id: 1, label: LEG_B, length: 0.2844670128988447, volume: 0.2781533151157774, height: 0.2508050089445437}
- {id: 2, label: ARM_A, length: 0.08519304585612361, volume: 0.19948223788292824,
  height: 0.6076923076923076}
- {id: 3, label: HEAD_UPARM, length: 0.10696982305017246, volume: 0.16237595282611825,
  height: 0.8615384615384615}
- {id: 4, label: LEG_A, length: 0.29891277982089987, volume: 0.2554293110887387, height: 0.245104895104895}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
