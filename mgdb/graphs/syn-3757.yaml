id: syn-3757
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 240
nodes:
- {id: 0, label: LOWARM_A, length: 0.07439718741108266, volume: 0.05293311744924648,
  height: 0.5177489177489178}
- {id: 1, label: LEG_B, length: 0.2577591269496214, volume: 0.17025781541910573, height: 0.25995143068313803}
- {id: 2, label: BODY, length: 0.017316786677612505, volume: 0.01681404907211359,
  height: 0.5440115440115441}
- {id: 3, label: BODY_ARM, length: 0.10035380080860042, volume: 0.2662847178976211,
  height: 0.6688311688311689}
- {id: 4, label: LEG_A, length: 0.2807344761757521, volume: 0.23701581766097896, height: 0.2848484848484849}
- {id: 5, label: HEAD_UPARM, length: 0.11162817853908757, volume: 0.16427948686013202,
  height: 0.8896103896103895}
- {id: 6, label: ARM_A, length: 0.15781044343824335, volume: 0.09241499564080209,
  height: 0.6711688311688311}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
