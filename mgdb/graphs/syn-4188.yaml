id: syn-4188
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 300
nodes:
- {id: 0, label: HEAD, length: 0.08581368752050009, volume: 0.11622051417969786, height: 0.9141604010025061}
- {id: 1, label: ARM_B, length: 0.17406026849006795, volume: 0.10045056983832494,
  height: 0.8588659147869674}
- {id: 2, label: BODY, length: 0.02955119474259191, volume: 0.030082162735223964,
  height: 0.7912280701754385}
- {id: 3, label: ARM_A, length: 0.1629141763164498, volume: 0.10442618605883913, height: 0.7382518796992481}
- {id: 4, label: LOWBODY, length: 0.07806721264539586, volume: 0.17598727802809436,
  height: 0.6835357624831309}
- {id: 5, label: LEG_B, length: 0.2392527940084583, volume: 0.21070765968725155, height: 0.6112650046168051}
- {id: 6, label: LEG_A, length: 0.23034066627653607, volume: 0.26212562947256823,
  height: 0.2961479786422578}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
