id: syn-3766
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 480
nodes:
- {id: 0, label: LEG_B, length: 0.25170801509873103, volume: 0.1586048879837067, height: 0.2018011161846778}
- {id: 1, label: BODY_LEGS, length: 0.2076942553419469, volume: 0.46321283095723015,
  height: 0.6239399869536856}
- {id: 2, label: HEAD_UPARM, length: 0.09892657780703136, volume: 0.12563645621181263,
  height: 0.904109589041096}
- {id: 3, label: LEG_A, length: 0.261451891774987, volume: 0.16013238289205703, height: 0.20795825179386818}
- {id: 4, label: ARM_A, length: 0.1802192599773037, volume: 0.09241344195519346, height: 0.6816438356164384}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
