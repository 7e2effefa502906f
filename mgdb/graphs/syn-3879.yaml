id: syn-3879
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1230
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1230
nodes:
- {id: 0, label: LEG_B, length: 0.2589986453103377, volume: 0.2566214674946141, height: 0.34395527603074755}
- {id: 1, label: LEG_A, length: 0.19129979620412083, volume: 0.24420225573438098,
  height: 0.4907829104315766}
- {id: 2, label: BODY, length: 0.07685261536506972, volume: 0.17576986440248385, height: 0.8513436249285304}
- {id: 3, label: ARM_A, length: 0.20436163005399638, volume: 0.09593207451527057,
  height: 0.8350578210590383}
- {id: 4, label: ARM_B, length: 0.17758992100467264, volume: 0.10847801292611838,
  height: 0.7579700715679895}
- {id: 5, label: HEAD, length: 0.09089739206180263, volume: 0.11899632492713219, height: 0.9834905660377358}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
