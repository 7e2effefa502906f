id: syn-3763
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 420
nodes:
- {id: 0, label: ARM_B, length: 0.11273290308013428, volume: 0.1172037422037422, height: 0.6690140845070421}
- {id: 1, label: LEG_B, length: 0.26249463288918107, volume: 0.23141891891891891,
  height: 0.2826727808712741}
- {id: 2, label: HEAD, length: 0.09877359949498776, volume: 0.1522869022869023, height: 0.8864954432477218}
- {id: 3, label: BODY, length: 0.08690317393017631, volume: 0.15371621621621623, height: 0.6630552546045505}
- {id: 4, label: LEG_A, length: 0.27948142135517934, volume: 0.2295997920997921, height: 0.2697965571205007}
- {id: 5, label: ARM_A, length: 0.1596142692503414, volume: 0.11577442827442827, height: 0.6889671361502349}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
