id: syn-3022
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 0
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19884791276885874, volume: 0.09416303493605772,
  height: 0.7537570830253758}
- {id: 1, label: LEG_B, length: 0.18956704302516933, volume: 0.13767235836250624,
  height: 0.19808833223467373}
- {id: 2, label: BODY, length: 0.07191771401945787, volume: 0.11981138815460456, height: 0.7137533875338754}
- {id: 3, label: HEAD_UPARM, length: 0.10398591586882353, volume: 0.17353718653997285,
  height: 0.896115627822945}
- {id: 4, label: LEG_A, length: 0.19668185185338224, volume: 0.12309780667285847,
  height: 0.19191270860077023}
- {id: 5, label: BODY_LEGS, length: 0.10719677204828913, volume: 0.2667000071443881,
  height: 0.5248181429182713}
- {id: 6, label: ARM_A, length: 0.1318027904160191, volume: 0.08501821818961207, height: 0.6069282431954756}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [5, 6]
