id: syn-4601
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 465
nodes:
- {id: 0, label: LEG_B, length: 0.2514968970299172, volume: 0.2559245283018868, height: 0.28690344062153156}
- {id: 1, label: LEG_A, length: 0.18476966602806386, volume: 0.25245283018867926,
  height: 0.47977941176470584}
- {id: 2, label: LOWBODY, length: 0.05710720536333794, volume: 0.12060377358490566,
  height: 0.7073529411764705}
- {id: 3, label: BODY, length: 0.025275955283735663, volume: 0.025509433962264152,
  height: 0.7852941176470588}
- {id: 4, label: LOWBODY, length: 0.012834551524916415, volume: 0.01577358490566038,
  height: 0.7696078431372549}
- {id: 5, label: LOWBODY, length: 0.05393131209481009, volume: 0.026716981132075473,
  height: 0.7205882352941175}
- {id: 6, label: ARM_A, length: 0.1543074987540395, volume: 0.07871698113207547, height: 0.7195378151260505}
- {id: 7, label: ARM_B, length: 0.16396615701042816, volume: 0.09033962264150944,
  height: 0.637423935091278}
- {id: 8, label: HEAD, length: 0.09631075691075126, volume: 0.1339622641509434, height: 0.9039792387543254}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [7, 8]
