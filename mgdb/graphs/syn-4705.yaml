id: syn-4705
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1905
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1905
nodes:
- {id: 0, label: LEG_B, length: 0.21167911861187802, volume: 0.16336489439184268,
  height: 0.2157375145180023}
- {id: 1, label: BODY_LEGS, length: 0.14470822799887986, volume: 0.32476329206118,
  height: 0.6281939605110337}
- {id: 2, label: LEG_A, length: 0.21942498144072645, volume: 0.15775673707210489,
  height: 0.22099940511600236}
- {id: 3, label: ARM_B, length: 0.18172072165283415, volume: 0.11609613983976695,
  height: 0.8171963537817196}
- {id: 4, label: HEAD_UPARM, length: 0.08912220662336813, volume: 0.15345957756737075,
  height: 0.9019607843137256}
- {id: 5, label: ARM_A, length: 0.15334474367231324, volume: 0.08455935906773489,
  height: 0.7018449030644153}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
