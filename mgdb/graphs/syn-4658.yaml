id: syn-4658
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 105
nodes:
- {id: 0, label: LEG_B, length: 0.24096045685262762, volume: 0.2201191463690521, height: 0.37745879851143016}
- {id: 1, label: HEAD, length: 0.04710067876217294, volume: 0.07465500339340925, height: 0.9722222222222222}
- {id: 2, label: ARM_A, length: 0.1647803488336121, volume: 0.1033104592413845, height: 0.676098849273722}
- {id: 3, label: ARM_A, length: 0.049272902769707756, volume: 0.07457959429907246,
  height: 0.9100877192982457}
- {id: 4, label: BODY, length: 0.08892651045962309, volume: 0.1962144634642938, height: 0.8336988304093567}
- {id: 5, label: HEAD, length: 0.05407561697192364, volume: 0.02096372822562401, height: 0.8706952566601691}
- {id: 6, label: LEG_A, length: 0.24494232027565765, volume: 0.26868260312193654,
  height: 0.39651665395372493}
- {id: 7, label: ARM_B, length: 0.05143682160942722, volume: 0.027222683055576503,
  height: 0.8940058479532164}
- {id: 8, label: LOWARM_A, length: 0.05850434346524796, volume: 0.014252318829650857,
  height: 0.7900053163211059}
edges:
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [1, 7]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
