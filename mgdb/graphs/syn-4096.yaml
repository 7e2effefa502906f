id: syn-4096
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_A, length: 0.18267867506978333, volume: 0.0814686611447645, height: 0.6545454545454545}
- {id: 1, label: BODY_ARM, length: 0.11103844497121551, volume: 0.23216714056125604,
  height: 0.7202380952380952}
- {id: 2, label: HEAD_UPARM, length: 0.09614258470379873, volume: 0.15329459760168132,
  height: 0.9090909090909091}
- {id: 3, label: LEG_B, length: 0.19047898489089626, volume: 0.10285573000370875,
  height: 0.16363636363636364}
- {id: 4, label: LEG_A, length: 0.20737232391487076, volume: 0.08913339102484856,
  height: 0.16703985669502908}
- {id: 5, label: BODY_LEGS, length: 0.1365574601731622, volume: 0.2842131289405365,
  height: 0.47422274695001965}
- {id: 6, label: LOWARM_A, length: 0.07573152627627336, volume: 0.056867350723204355,
  height: 0.588023088023088}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
