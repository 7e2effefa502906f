id: syn-0922
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 1
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.2607815527626162, volume: 0.23945705992829092,
  height: 0.9010942760942762}
- {id: 1, label: LOWBODY, length: 0.08312672164953552, volume: 0.19566330886119168,
  height: 0.6736111111111112}
- {id: 2, label: BODY, length: 0.024658169887990595, volume: 0.033122759091685154,
  height: 0.8009259259259259}
- {id: 3, label: LEG_B, length: 0.2407924394778513, volume: 0.23416424790848556, height: 0.27901234567901223}
- {id: 4, label: ARM_A, length: 0.13527160886497291, volume: 0.08135564282055659,
  height: 0.9202441077441079}
- {id: 5, label: LEG_A, length: 0.2553695073570334, volume: 0.21623698138978997, height: 0.27241161616161613}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 5]
