id: syn-4514
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 735
nodes:
- {id: 0, label: BODY_LEGS, length: 0.41082330451322235, volume: 0.6369251314581421,
  height: 0.42550505050505055}
- {id: 1, label: ARM_B, length: 0.18094007361089443, volume: 0.10166096319172022,
  height: 0.7033189033189033}
- {id: 2, label: LOWBODY, length: 0.03820212842115961, volume: 0.02170102662549036,
  height: 0.8439393939393941}
- {id: 3, label: ARM_A, length: 0.19585956433714166, volume: 0.08288122861196895,
  height: 0.6647382920110194}
- {id: 4, label: BODY, length: 0.021892467457968065, volume: 0.015107253150822135,
  height: 0.8686868686868688}
- {id: 5, label: HEAD, length: 0.08480223242183174, volume: 0.11735247475169017, height: 0.9436363636363636}
- {id: 6, label: LOWBODY, length: 0.06748022923778198, volume: 0.024371922210166097,
  height: 0.8000000000000002}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
