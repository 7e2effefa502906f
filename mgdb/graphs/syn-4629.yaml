id: syn-4629
topology: BODY+BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3345
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3345
nodes:
- {id: 0, label: LOWARM_B, length: 0.11332234493130215, volume: 0.07771528741509022,
  height: 0.6145833333333334}
- {id: 1, label: BODY, length: 0.030251633551007327, volume: 0.028485866627711635,
  height: 0.6130952380952381}
- {id: 2, label: LEG_B, length: 0.23345445488795977, volume: 0.1500255642392813, height: 0.22640497640497648}
- {id: 3, label: BODY_LEGS, length: 0.07376002630366732, volume: 0.12862464392666714,
  height: 0.5115995115995116}
- {id: 4, label: HEAD_BODY_ARMS, length: 0.20094848466816626, volume: 0.37835074136293917,
  height: 0.8214285714285714}
- {id: 5, label: LEG_A, length: 0.24418569255998962, volume: 0.1411876415163246, height: 0.2035002035002035}
- {id: 6, label: LOWARM_A, length: 0.10407736309790763, volume: 0.09561025491198598,
  height: 0.5535714285714286}
edges:
- [0, 1]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [3, 6]
