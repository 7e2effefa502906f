id: syn-4124
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_A, length: 0.16189122007433762, volume: 0.07833804990995626,
  height: 0.9679089026915112}
- {id: 1, label: HEAD, length: 0.06933753776279017, volume: 0.10946745562130178, height: 0.9053030303030306}
- {id: 2, label: BODY, length: 0.024763909833920163, volume: 0.02444044250064317,
  height: 0.8333333333333334}
- {id: 3, label: ARM_B, length: 0.18914332574658219, volume: 0.08901466426550038,
  height: 0.7640692640692642}
- {id: 4, label: LOWBODY, length: 0.08802838268135772, volume: 0.17391304347826086,
  height: 0.7271825396825398}
- {id: 5, label: LEG_A, length: 0.2442189062784654, volume: 0.2608695652173913, height: 0.7236772486772484}
- {id: 6, label: LEG_B, length: 0.22261671762254667, volume: 0.26395677900694625,
  height: 0.3128306878306879}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
