id: syn-3970
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3990
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3990
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.27654758520812217, volume: 0.22451331967213112,
  height: 0.8022440392706872}
- {id: 1, label: ARM_A, length: 0.1588330465066719, volume: 0.08683401639344263, height: 0.8129032258064516}
- {id: 2, label: BODY, length: 0.07140989917035795, volume: 0.1723872950819672, height: 0.5416666666666666}
- {id: 3, label: LEG_B, length: 0.24027255694616692, volume: 0.25909323770491804,
  height: 0.24347158218125955}
- {id: 4, label: LEG_A, length: 0.25293691216868114, volume: 0.25717213114754095,
  height: 0.21812596006144394}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
