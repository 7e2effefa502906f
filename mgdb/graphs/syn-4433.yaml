id: syn-4433
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2610
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2610
nodes:
- {id: 0, label: ARM_A, length: 0.14657305702977697, volume: 0.1016640665626625, height: 0.7069597069597069}
- {id: 1, label: BODY, length: 0.1359701409277492, volume: 0.35075403016120643, height: 0.6011904761904762}
- {id: 2, label: UNLABELED, length: 0.015375068458931447, volume: 0.006890275611024441,
  height: 0.761904761904762}
- {id: 3, label: HEAD, length: 0.08206016167308137, volume: 0.10595423816952677, height: 0.8571428571428571}
- {id: 4, label: LEG_A, length: 0.21725370393824367, volume: 0.17459698387935516,
  height: 0.21573751451800233}
- {id: 5, label: ARM_B, length: 0.17827271147350768, volume: 0.09113364534581382,
  height: 0.8760262725779967}
- {id: 6, label: LEG_B, length: 0.2244951564987098, volume: 0.1690067602704108, height: 0.22649572649572644}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
