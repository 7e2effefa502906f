id: syn-4062
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2130
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2130
nodes:
- {id: 0, label: LEG_B, length: 0.19467976811718996, volume: 0.14652195362604836,
  height: 0.1790633608815427}
- {id: 1, label: ARM_B, length: 0.17475491477719085, volume: 0.08978786383818452,
  height: 0.801564027370479}
- {id: 2, label: LEG_A, length: 0.03407133080352591, volume: 0.05685742476566355,
  height: 0.3424242424242424}
- {id: 3, label: BODY_LEGS, length: 0.14547667171197504, volume: 0.40453872718302913,
  height: 0.44913419913419916}
- {id: 4, label: BODY, length: 0.01548428882979833, volume: 0.012086827824370991,
  height: 0.7070707070707071}
- {id: 5, label: HEAD, length: 0.0853235293938446, volume: 0.10199802664035522, height: 0.8636363636363636}
- {id: 6, label: LEG_B, length: 0.04639974283326353, volume: 0.01751356684755797,
  height: 0.37777777777777777}
- {id: 7, label: ARM_A, length: 0.14684060276551222, volume: 0.08004440059200789,
  height: 0.7979020979020981}
- {id: 8, label: LEG_A, length: 0.15696915076769954, volume: 0.09065120868278244,
  height: 0.1564935064935065}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 6]
- [2, 8]
- [3, 4]
- [4, 5]
- [4, 7]
- [5, 7]
- [6, 8]
