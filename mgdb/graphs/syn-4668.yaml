id: syn-4668
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 285
nodes:
- {id: 0, label: ARM_B, length: 0.12727108974669607, volume: 0.08638546982888021,
  height: 0.7089473684210525}
- {id: 1, label: LEG_B, length: 0.21464665115058637, volume: 0.22845992194536177,
  height: 0.28289473684210525}
- {id: 2, label: LOWBODY, length: 0.011284982079724908, volume: 0.010357250075052536,
  height: 0.5789473684210525}
- {id: 3, label: UNLABELED, length: 0.012553103002806999, volume: 0.005028519963974782,
  height: 0.7236842105263157}
- {id: 4, label: ARM_A, length: 0.04271822807668968, volume: 0.07032422695887121,
  height: 0.7801535087719298}
- {id: 5, label: LOWBODY, length: 0.050013366479343506, volume: 0.06552086460522366,
  height: 0.6513157894736842}
- {id: 6, label: LEG_A, length: 0.22487612246317323, volume: 0.21472530771540077,
  height: 0.2894736842105263}
- {id: 7, label: LOWBODY, length: 0.06528819223613949, volume: 0.058766136295406786,
  height: 0.632591093117409}
- {id: 8, label: HEAD, length: 0.07202378390538958, volume: 0.13779645752026418, height: 0.9138471177944859}
- {id: 9, label: BODY, length: 0.051480532934310055, volume: 0.036400480336235365,
  height: 0.6959064327485378}
- {id: 10, label: ARM_A, length: 0.06712917133766545, volume: 0.07460222155508855,
  height: 0.7646198830409356}
- {id: 11, label: LOWARM_A, length: 0.06071477658747466, volume: 0.011633143200240168,
  height: 0.6214574898785423}
edges:
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 6]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 9]
- [4, 8]
- [4, 9]
- [4, 10]
- [5, 7]
- [7, 10]
- [7, 11]
- [8, 10]
- [10, 11]
