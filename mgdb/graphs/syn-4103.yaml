id: syn-4103
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 420
nodes:
- {id: 0, label: ARM_B, length: 0.2177514924764923, volume: 0.09331602855288773, height: 0.8218644781144783}
- {id: 1, label: LOWBODY, length: 0.09185317872340121, volume: 0.19870214146658013,
  height: 0.5913547237076648}
- {id: 2, label: BODY, length: 0.029219227305408796, volume: 0.0299805321219987, height: 0.7098484848484847}
- {id: 3, label: HEAD, length: 0.07450566319092738, volume: 0.1072031148604802, height: 0.8065268065268065}
- {id: 4, label: LEG_B, length: 0.17268366573984248, volume: 0.0990266060999351, height: 0.1293988269794721}
- {id: 5, label: LEG_A, length: 0.15925713206955316, volume: 0.09059052563270603,
  height: 0.15909090909090903}
- {id: 6, label: BODY_LEGS, length: 0.10045030313673621, volume: 0.24555483452303697,
  height: 0.39772727272727276}
- {id: 7, label: ARM_A, length: 0.15427933735763832, volume: 0.13562621674237507,
  height: 0.6252805836139169}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 7]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
