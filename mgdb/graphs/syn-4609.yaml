id: syn-4609
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2085
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2085
nodes:
- {id: 0, label: LEG_B, length: 0.24391505214174825, volume: 0.24635590646826602,
  height: 0.24049165120593693}
- {id: 1, label: LEG_A, length: 0.23826857127691684, volume: 0.23102034618888553,
  height: 0.24526515151515152}
- {id: 2, label: LOWBODY, length: 0.08587102685330139, volume: 0.20665047069541453,
  height: 0.6083754208754208}
- {id: 3, label: HEAD, length: 0.07788569703457662, volume: 0.11683874886122078, height: 0.834753787878788}
- {id: 4, label: ARM_B, length: 0.15801582429411332, volume: 0.09990889766170664,
  height: 0.8249458874458876}
- {id: 5, label: BODY, length: 0.015057282306217097, volume: 0.013969025204980261,
  height: 0.7272727272727272}
- {id: 6, label: ARM_A, length: 0.18098654609312642, volume: 0.08525660491952626,
  height: 0.8555871212121212}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
