id: syn-4231
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 690
nodes:
- {id: 0, label: ARM_B, length: 0.1784621997654595, volume: 0.09879804517236825, height: 0.8058755760368663}
- {id: 1, label: HEAD, length: 0.07781961397965186, volume: 0.11227050587769119, height: 0.867857142857143}
- {id: 2, label: LEG_B, length: 0.21848409348775147, volume: 0.17210408136309602,
  height: 0.23214285714285715}
- {id: 3, label: BODY, length: 0.13274388769975565, volume: 0.35807687227578916, height: 0.6078571428571428}
- {id: 4, label: LEG_A, length: 0.2059990025288832, volume: 0.16365077268524633, height: 0.2714285714285714}
- {id: 5, label: ARM_A, length: 0.18649120253849838, volume: 0.09509972262580901,
  height: 0.8684523809523809}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
