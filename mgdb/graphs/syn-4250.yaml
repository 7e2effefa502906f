id: syn-4250
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 600
nodes:
- {id: 0, label: ARM_B, length: 0.19937385435394725, volume: 0.11523072819418512,
  height: 0.6497140522875817}
- {id: 1, label: HEAD, length: 0.08028141529214465, volume: 0.12203254201120299, height: 0.9023148148148148}
- {id: 2, label: BODY, length: 0.09460249731907754, volume: 0.21565750866897837, height: 0.66703216374269}
- {id: 3, label: LEG_B, length: 0.2237813283023798, volume: 0.2137903440917578, height: 0.27991452991453}
- {id: 4, label: ARM_A, length: 0.15141106500927956, volume: 0.09335822886102961,
  height: 0.7311921296296297}
- {id: 5, label: LEG_A, length: 0.2505498397231713, volume: 0.2399306481728461, height: 0.27645502645502645}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
