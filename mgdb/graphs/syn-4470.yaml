id: syn-4470
topology: ARM+BODY+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1815
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1815
nodes:
- {id: 0, label: UNLABELED, length: 0.050461412451690627, volume: 0.0017792086757603997,
  height: 0.5488888888888889}
- {id: 1, label: ARM_A, length: 0.12522473084170907, volume: 0.06134033720240616,
  height: 0.6916959064327485}
- {id: 2, label: LOWARM_A, length: 0.10509709937981007, volume: 0.09819537405744301,
  height: 0.7275}
- {id: 3, label: BODY_UPARM, length: 0.08529351205434761, volume: 0.15529950012708632,
  height: 0.7200000000000001}
- {id: 4, label: HEAD_UPARM, length: 0.10717587500587941, volume: 0.17343048377531134,
  height: 0.9}
- {id: 5, label: LEG_A, length: 0.2550756852075363, volume: 0.24858086927052442, height: 0.2875362318840579}
- {id: 6, label: LEG_B, length: 0.24801587767345837, volume: 0.23044988562229943,
  height: 0.3066666666666667}
- {id: 7, label: BODY, length: 0.02365580738556862, volume: 0.03092434126916885, height: 0.6133333333333332}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 7]
- [3, 4]
- [3, 7]
- [5, 6]
- [5, 7]
- [6, 7]
