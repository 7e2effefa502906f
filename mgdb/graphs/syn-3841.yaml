id: syn-3841
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 90
nodes:
- {id: 0, label: HEAD_UPARMS_BODY, length: 0.12077612155624849, volume: 0.21289997480473674,
  height: 0.8969748858447488}
- {id: 1, label: BODY_ARM, length: 0.10771441109367383, volume: 0.21201814058956917,
  height: 0.678082191780822}
- {id: 2, label: ARM_A, length: 0.1498810738404205, volume: 0.11388259007306628, height: 0.6709925498678203}
- {id: 3, label: LEG_A, length: 0.3055013938096055, volume: 0.22952884857646763, height: 0.2877826038534358}
- {id: 4, label: LEG_B, length: 0.31612699970005165, volume: 0.23167044595616026,
  height: 0.2622019279553525}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
