id: syn-3773
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 690
nodes:
- {id: 0, label: ARM_B, length: 0.16254216549216505, volume: 0.09060532065287238,
  height: 0.7317682317682316}
- {id: 1, label: LEG_B, length: 0.20626578236052429, volume: 0.12466263976352654,
  height: 0.19083694083694086}
- {id: 2, label: BODY, length: 0.048862695931822846, volume: 0.025575118879321426,
  height: 0.7840909090909091}
- {id: 3, label: HEAD, length: 0.08600116276025693, volume: 0.1217067215010924, height: 0.9017857142857142}
- {id: 4, label: LEG_A, length: 0.20626578236052429, volume: 0.13764297648117207,
  height: 0.19047619047619044}
- {id: 5, label: BODY_LEGS, length: 0.16239880692521863, volume: 0.3977637835753759,
  height: 0.5978504254366322}
- {id: 6, label: ARM_A, length: 0.1276636041694879, volume: 0.10204343914663924, height: 0.7272727272727271}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
