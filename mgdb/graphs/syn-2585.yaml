id: syn-2585
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.20634430887176686, volume: 0.14014786242365798,
  height: 0.20454545454545453}
- {id: 1, label: ARM_B, length: 0.15948719725502625, volume: 0.11614700525018751,
  height: 0.6402597402597402}
- {id: 2, label: LEG_A, length: 0.056813597287296846, volume: 0.11528983177970642,
  height: 0.5171192443919715}
- {id: 3, label: LOWBODY, length: 0.08009405477581454, volume: 0.18847101682202938,
  height: 0.6753246753246753}
- {id: 4, label: BODY, length: 0.02317497662407912, volume: 0.02785813779063538, height: 0.8051948051948051}
- {id: 5, label: HEAD, length: 0.07409441037932024, volume: 0.1054323368691739, height: 0.9155844155844155}
- {id: 6, label: ARM_A, length: 0.16578303829122573, volume: 0.07864566591663989,
  height: 0.8420611646418097}
- {id: 7, label: LEG_A, length: 0.2342084165154703, volume: 0.2280081431479696, height: 0.46955266955266967}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 7]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
