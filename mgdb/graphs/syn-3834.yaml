id: syn-3834
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2610
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2610
nodes:
- {id: 0, label: ARM_B, length: 0.1450279261210521, volume: 0.1007722007722008, height: 0.673913043478261}
- {id: 1, label: LEG_B, length: 0.26243625772251017, volume: 0.25122265122265125,
  height: 0.29170113041080775}
- {id: 2, label: HEAD, length: 0.10636713835682005, volume: 0.1460746460746461, height: 0.886021505376344}
- {id: 3, label: BODY, length: 0.07103109094276466, volume: 0.1263835263835264, height: 0.6780167264038233}
- {id: 4, label: LEG_A, length: 0.27335819988904797, volume: 0.2671814671814672, height: 0.2989247311827956}
- {id: 5, label: ARM_A, length: 0.14177938696780507, volume: 0.10836550836550839,
  height: 0.6912442396313364}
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
