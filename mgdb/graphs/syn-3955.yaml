id: syn-3955
topology: ARM*2+BODY_UPARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3540
nodes:
- {id: 0, label: LEG_B, length: 0.2619084149995201, volume: 0.22199949887246306, height: 0.29629934210526315}
- {id: 1, label: ARM_B, length: 0.11999772439315054, volume: 0.09984966173891256,
  height: 0.605843653250774}
- {id: 2, label: BODY_UPARM, length: 0.11090970352545428, volume: 0.19143071911801554,
  height: 0.6832430340557274}
- {id: 3, label: LEG_A, length: 0.2675377675041269, volume: 0.2335254322225006, height: 0.2642543859649122}
- {id: 4, label: HEAD_UPARM, length: 0.09515804895619322, volume: 0.15672763718366323,
  height: 0.894736842105263}
- {id: 5, label: ARM_A, length: 0.1444883406215549, volume: 0.09646705086444501, height: 0.6942355889724313}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
