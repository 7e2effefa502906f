id: syn-4643
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1365
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1365
nodes:
- {id: 0, label: ARM_B, length: 0.1629398244444691, volume: 0.0750053119909342, height: 0.8259740259740261}
- {id: 1, label: HEAD, length: 0.05334907957085278, volume: 0.1087895743324598, height: 0.7922077922077919}
- {id: 2, label: LEG_B, length: 0.19634241835277041, volume: 0.1757914866491961, height: 0.3282229965156795}
- {id: 3, label: BODY, length: 0.02033486715643846, volume: 0.013244564062610665,
  height: 0.7196428571428573}
- {id: 4, label: LOWBODY, length: 0.051808105975526084, volume: 0.0519866846093916,
  height: 0.6436507936507938}
- {id: 5, label: BODY_LEGS, length: 0.11786009127757559, volume: 0.27225724201430695,
  height: 0.5258928571428572}
- {id: 6, label: LEG_A, length: 0.22221503398532538, volume: 0.1930731638218004, height: 0.2282392026578073}
- {id: 7, label: ARM_A, length: 0.1751505792370422, volume: 0.10985197251930023, height: 0.6595238095238095}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
