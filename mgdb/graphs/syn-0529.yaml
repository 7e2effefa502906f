id: syn-0529
topology: ARM*2+BODY_LEGS+HEAD/c2
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: legs_together
nodes:
- {id: 0, label: UNLABELED, length: 0.0510565390830734, volume: 0.0025566918630502444,
  height: 0.8653061224489795}
- {id: 1, label: ARM_B, length: 0.19595112441076834, volume: 0.10004446420631391,
  height: 0.8804761904761905}
- {id: 2, label: BODY_LEGS, length: 0.3377437471753791, volume: 0.6685193419297465,
  height: 0.37955665024630536}
- {id: 3, label: HEAD, length: 0.1720717546484643, volume: 0.12850155624722098, height: 0.9522167487684731}
- {id: 4, label: ARM_A, length: 0.19212029559924135, volume: 0.0985993775011116, height: 0.8804761904761906}
- {id: 5, label: UNLABELED, length: 0.0510565390830734, volume: 0.0017785682525566916,
  height: 0.8653061224489795}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
