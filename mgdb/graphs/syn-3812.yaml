id: syn-3812
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1890
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1890
nodes:
- {id: 0, label: ARM_A, length: 0.15439071973751817, volume: 0.09823031546550397,
  height: 0.6804861804861805}
- {id: 1, label: LEG_A, length: 0.2631402182781984, volume: 0.23826622210823287, height: 0.2557720057720058}
- {id: 2, label: BODY, length: 0.015652891855959476, volume: 0.014362657091561936,
  height: 0.7546897546897545}
- {id: 3, label: HEAD, length: 0.1037047353940956, volume: 0.160425750192357, height: 0.8891293891293891}
- {id: 4, label: LOWBODY, length: 0.08038747853095968, volume: 0.1582457040266735,
  height: 0.6487734487734488}
- {id: 5, label: ARM_B, length: 0.13015362510643905, volume: 0.11887663503462426,
  height: 0.666883116883117}
- {id: 6, label: LEG_B, length: 0.25257033109682975, volume: 0.2115927160810464, height: 0.25616412572934294}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
