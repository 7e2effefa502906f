id: syn-2562
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23294013398545524, volume: 0.2469200800252711, height: 0.2927694170558727}
- {id: 1, label: ARM_B, length: 0.1804227144739522, volume: 0.10087396019795725, height: 0.8142037302725968}
- {id: 2, label: BODY, length: 0.08661280120841802, volume: 0.20595977677161206, height: 0.6892502258355917}
- {id: 3, label: HEAD, length: 0.08043939103510554, volume: 0.10750763398968095, height: 0.9131994261119082}
- {id: 4, label: LEG_A, length: 0.25413219711530355, volume: 0.2521849004948931, height: 0.2756910569105691}
- {id: 5, label: ARM_A, length: 0.1654527621817655, volume: 0.08655364852058545, height: 0.7195121951219514}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
