id: syn-4574
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1455
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1455
nodes:
- {id: 0, label: LEG_B, length: 0.2463698781724525, volume: 0.23279622540728212, height: 0.26095238095238094}
- {id: 1, label: LEG_A, length: 0.25355540910105345, volume: 0.22202439241520522,
  height: 0.24878787878787875}
- {id: 2, label: LOWBODY, length: 0.08458945660315248, volume: 0.20510994391524973,
  height: 0.6272592592592592}
- {id: 3, label: ARM_B, length: 0.15552587072865387, volume: 0.09943915249710673,
  height: 0.8711111111111111}
- {id: 4, label: BODY, length: 0.016375858295993733, volume: 0.013442535386806731,
  height: 0.7451851851851852}
- {id: 5, label: HEAD, length: 0.08451323997259713, volume: 0.12196207602599483, height: 0.86}
- {id: 6, label: ARM_A, length: 0.15907028712609672, volume: 0.10522567435235466,
  height: 0.8131555555555555}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
