id: syn-3799
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1500
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1500
nodes:
- {id: 0, label: ARM_A, length: 0.13617819575708776, volume: 0.11451591599524501,
  height: 0.7478532396565185}
- {id: 1, label: LEG_A, length: 0.27698044258227644, volume: 0.2718267071721041, height: 0.2947176684881603}
- {id: 2, label: BODY, length: 0.05704248961196708, volume: 0.13657376832650905, height: 0.6885245901639343}
- {id: 3, label: HEAD, length: 0.11298258142856508, volume: 0.1437062475234447, height: 0.8821721311475409}
- {id: 4, label: LEG_B, length: 0.2579278178231608, volume: 0.23986263373398495, height: 0.2907884465261514}
- {id: 5, label: ARM_B, length: 0.15888847279694268, volume: 0.09351472724871218,
  height: 0.7304918032786886}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
