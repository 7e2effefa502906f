id: syn-0417
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: pose
  name: hands_clasped
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
nodes:
- {id: 0, label: ARM_C, length: 0.270373271117742, volume: 0.19858989424206816, height: 0.7915468660149511}
- {id: 1, label: LEG_B, length: 0.2457271875224098, volume: 0.234697147740626, height: 0.2722829212190913}
- {id: 2, label: LOWBODY, length: 0.04932710957089535, volume: 0.04422604422604423,
  height: 0.6928746928746929}
- {id: 3, label: BODY, length: 0.027142366922540757, volume: 0.02296763166328384,
  height: 0.861003861003861}
- {id: 4, label: LOWBODY, length: 0.04334272769095019, volume: 0.10511697468219207,
  height: 0.6283783783783784}
- {id: 5, label: HEAD, length: 0.052832679313747376, volume: 0.09924153402414272,
  height: 0.9324324324324326}
- {id: 6, label: LOWBODY, length: 0.03735834581100501, volume: 0.05501548979809849,
  height: 0.7381756756756755}
- {id: 7, label: LOWBODY, length: 0.024663554785447683, volume: 0.015596624292276467,
  height: 0.8351351351351352}
- {id: 8, label: LEG_A, length: 0.24923275726526187, volume: 0.22454865933126802,
  height: 0.271995399654974}
edges:
- [0, 6]
- [0, 7]
- [1, 4]
- [1, 8]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 8]
- [5, 7]
- [6, 7]
