id: syn-1691
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17912407712838874, volume: 0.10746325634663105,
  height: 0.6242467210209145}
- {id: 1, label: LEG_B, length: 0.24994569095608035, volume: 0.25176560412292426,
  height: 0.22664835164835162}
- {id: 2, label: BODY, length: 0.07702423216500706, volume: 0.1876312273334606, height: 0.5720749838396898}
- {id: 3, label: HEAD, length: 0.07718924548552186, volume: 0.11328497804924603, height: 0.7630494505494505}
- {id: 4, label: LEG_A, length: 0.2460723012540574, volume: 0.2415537316281733, height: 0.22664835164835162}
- {id: 5, label: ARM_A, length: 0.17064445301094452, volume: 0.0983012025195648, height: 0.8300137362637362}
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
