id: syn-0105
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: rest
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17700714617351798, volume: 0.10367292984609573,
  height: 0.7398119122257054}
- {id: 1, label: LEG_B, length: 0.24708340465300102, volume: 0.2535171371919554, height: 0.26785714285714285}
- {id: 2, label: BODY, length: 0.07159653558361208, volume: 0.18685676517798128, height: 0.6696428571428571}
- {id: 3, label: HEAD, length: 0.08332955941726088, volume: 0.11339816825606647, height: 0.8953399541634834}
- {id: 4, label: LEG_A, length: 0.24397620799909012, volume: 0.2407704654895666, height: 0.26785714285714285}
- {id: 5, label: ARM_A, length: 0.17700714617351798, volume: 0.10178453403833441,
  height: 0.7398119122257054}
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
