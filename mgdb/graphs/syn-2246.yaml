id: syn-2246
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18211729413301825, volume: 0.11333077218593932,
  height: 0.8045843045843046}
- {id: 1, label: LEG_B, length: 0.2479558842683557, volume: 0.2537072608528621, height: 0.2764423076923077}
- {id: 2, label: BODY, length: 0.07428685491322544, volume: 0.155589704187476, height: 0.6675213675213676}
- {id: 3, label: HEAD, length: 0.09383925315994966, volume: 0.1283134844410296, height: 0.8903133903133903}
- {id: 4, label: LEG_A, length: 0.2196834193924327, volume: 0.23603534383403768, height: 0.4682692307692307}
- {id: 5, label: ARM_A, length: 0.18211729413301822, volume: 0.11302343449865541,
  height: 0.8041958041958043}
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
