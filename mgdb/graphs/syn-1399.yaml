id: syn-1399
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.16897473255298853, volume: 0.10671140939597316,
  height: 0.7507692307692307}
- {id: 1, label: LEG_B, length: 0.27038620572311456, volume: 0.26348993288590605,
  height: 0.26018099547511314}
- {id: 2, label: BODY, length: 0.0761673581896844, volume: 0.17422818791946307, height: 0.6738782051282051}
- {id: 3, label: HEAD, length: 0.09207943808353057, volume: 0.11221476510067115, height: 0.8966817496229261}
- {id: 4, label: LEG_A, length: 0.22320233132184164, volume: 0.24322147651006712,
  height: 0.4687304565353346}
- {id: 5, label: ARM_A, length: 0.1691899341288402, volume: 0.10013422818791946, height: 0.749506903353057}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
