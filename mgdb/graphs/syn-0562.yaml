id: syn-0562
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18019404525571645, volume: 0.0984916704187303, height: 0.8571428571428572}
- {id: 1, label: BODY, length: 0.08325408009701817, volume: 0.19720846465556055, height: 0.679591836734694}
- {id: 2, label: HEAD, length: 0.07739420994931857, volume: 0.12663214768122466, height: 0.8990476190476191}
- {id: 3, label: LEG_B, length: 0.22931281416373564, volume: 0.2476361999099505, height: 0.428937728937729}
- {id: 4, label: ARM_A, length: 0.18394984211194781, volume: 0.09759117514633048,
  height: 0.8571428571428572}
- {id: 5, label: LEG_A, length: 0.24589500842226344, volume: 0.23244034218820353,
  height: 0.26739130434782604}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
