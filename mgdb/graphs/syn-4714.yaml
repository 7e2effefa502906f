id: syn-4714
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 105
nodes:
- {id: 0, label: ARM_B, length: 0.16267360536123857, volume: 0.09696505638312683,
  height: 0.6153846153846154}
- {id: 1, label: LEG_B, length: 0.2059045181613323, volume: 0.17882500348043995, height: 0.20943668753009143}
- {id: 2, label: HEAD, length: 0.10861147879788, volume: 0.15550605596547404, height: 0.880597014925373}
- {id: 3, label: UNLABELED, length: 0.016915866032831756, volume: 0.004803007100097453,
  height: 0.7462686567164178}
- {id: 4, label: BODY_LEGS, length: 0.12861486227214927, volume: 0.29423639147988306,
  height: 0.5820895522388059}
- {id: 5, label: LEG_A, length: 0.2115019447597364, volume: 0.1669218989280245, height: 0.2099181511795859}
- {id: 6, label: ARM_A, length: 0.16577772461483173, volume: 0.1027425866629542, height: 0.600459242250287}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
