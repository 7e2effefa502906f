id: syn-4543
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 375
nodes:
- {id: 0, label: UNLABELED, length: 0.020843173291027875, volume: 0.001659098847362906,
  height: 0.6071428571428572}
- {id: 1, label: UNLABELED, length: 0.025413565605249013, volume: 0.001659098847362906,
  height: 0.6000000000000001}
- {id: 2, label: ARM_B, length: 0.16854170500192767, volume: 0.11054837582954942,
  height: 0.7571428571428571}
- {id: 3, label: BODY, length: 0.031208590849159095, volume: 0.03396786587495634,
  height: 0.7936507936507936}
- {id: 4, label: HEAD, length: 0.06496651301156528, volume: 0.1139538945162417, height: 0.9206349206349208}
- {id: 5, label: BODY_LEGS, length: 0.112363357750216, volume: 0.3154034229828851,
  height: 0.6142857142857141}
- {id: 6, label: ARM_A, length: 0.1674811091493314, volume: 0.08033531260915124, height: 0.8272577996715927}
- {id: 7, label: LEG_B, length: 0.20464882756984268, volume: 0.15979741529863778,
  height: 0.22301587301587303}
- {id: 8, label: LEG_A, length: 0.20453315777168102, volume: 0.1826755151938526, height: 0.2634453781512605}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
