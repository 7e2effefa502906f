id: syn-4038
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1410
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1410
nodes:
- {id: 0, label: ARM_B, length: 0.17267319330396477, volume: 0.08185675068629898,
  height: 0.8357715081853013}
- {id: 1, label: HEAD, length: 0.07751954091637939, volume: 0.10955827302221115, height: 0.8253367003367001}
- {id: 2, label: BODY, length: 0.02528716155204665, volume: 0.03369104067881208, height: 0.7222222222222221}
- {id: 3, label: LEG_B, length: 0.21221729179343662, volume: 0.17831295233341654,
  height: 0.24979524979524975}
- {id: 4, label: BODY_LEGS, length: 0.12535415565415184, volume: 0.3271774394809085,
  height: 0.5342555994729907}
- {id: 5, label: LEG_A, length: 0.21632780102286892, volume: 0.17444472173696032,
  height: 0.23365231259968103}
- {id: 6, label: ARM_A, length: 0.1706208557571516, volume: 0.09495882206139258, height: 0.6863075196408529}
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
