id: syn-4425
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2640
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2640
nodes:
- {id: 0, label: ARM_A, length: 0.11521639786395826, volume: 0.08209549071618036,
  height: 0.6703899666862633}
- {id: 1, label: UNLABELED, length: 0.02564213753303055, volume: 0.0005305039787798408,
  height: 0.9845679012345679}
- {id: 2, label: HEAD, length: 0.08497685462265397, volume: 0.1379310344827586, height: 0.8142661179698217}
- {id: 3, label: BODY, length: 0.016760900097339444, volume: 0.016710875331564984,
  height: 0.7050754458161866}
- {id: 4, label: LEG_A, length: 0.24629771725013275, volume: 0.2315649867374005, height: 0.24195660306771413}
- {id: 5, label: ARM_B, length: 0.1795455069995888, volume: 0.11312997347480104, height: 0.8205761316872426}
- {id: 6, label: UNLABELED, length: 0.012924430748523279, volume: 0.00039787798408488057,
  height: 0.9753086419753088}
- {id: 7, label: LOWBODY, length: 0.08649503118172827, volume: 0.17612732095490713,
  height: 0.6043895747599451}
- {id: 8, label: LEG_B, length: 0.23214102370304457, volume: 0.2415119363395225, height: 0.2531844013325495}
edges:
- [0, 2]
- [0, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [3, 5]
- [3, 7]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 7]
- [7, 8]
