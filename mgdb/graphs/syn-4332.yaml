id: syn-4332
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:990
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 990
nodes:
- {id: 0, label: LEG_A, length: 0.26425535147168644, volume: 0.2347350605389923, height: 0.26722652885443576}
- {id: 1, label: BODY, length: 0.04868208091481185, volume: 0.06626741309725295, height: 0.7152777777777778}
- {id: 2, label: ARM_A, length: 0.14285815388690712, volume: 0.11105324827496418,
  height: 0.6805555555555555}
- {id: 3, label: LOWBODY, length: 0.04644229868961962, volume: 0.09373779455800026,
  height: 0.6168981481481481}
- {id: 4, label: LEG_B, length: 0.26830392722953667, volume: 0.21794037234735059,
  height: 0.25925925925925924}
- {id: 5, label: ARM_B, length: 0.11975290454813033, volume: 0.07694310636635854,
  height: 0.6280864197530864}
- {id: 6, label: HEAD_UPARMS_BODY, length: 0.10970528325930805, volume: 0.1993230048170811,
  height: 0.8819444444444445}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 6]
- [3, 4]
- [3, 5]
