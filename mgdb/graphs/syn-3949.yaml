id: syn-3949
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3360
nodes:
- {id: 0, label: LOWARM_A, length: 0.0518822221853238, volume: 0.06023006333204084,
  height: 0.550986842105263}
- {id: 1, label: LEG_B, length: 0.2539186872005559, volume: 0.18081943905906683, height: 0.2530599755201957}
- {id: 2, label: BODY, length: 0.02028171855320695, volume: 0.018482616001033996,
  height: 0.5361842105263157}
- {id: 3, label: BODY_ARM, length: 0.12090610605806136, volume: 0.276851492826677,
  height: 0.6578947368421051}
- {id: 4, label: LEG_A, length: 0.2626953757547686, volume: 0.21856016543880058, height: 0.25175438596491223}
- {id: 5, label: HEAD_UPARM, length: 0.1121654072636199, volume: 0.16001033992503555,
  height: 0.888157894736842}
- {id: 6, label: ARM_A, length: 0.17815048298446354, volume: 0.08504588341734522,
  height: 0.617513611615245}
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
