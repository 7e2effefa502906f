id: syn-0517
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1773732068178313, volume: 0.09937304075235111, height: 0.6989473684210525}
- {id: 1, label: LEG_B, length: 0.2337416396491426, volume: 0.2600835945663532, height: 0.2534113060428851}
- {id: 2, label: BODY, length: 0.07652308458210542, volume: 0.16489028213166146, height: 0.5889724310776943}
- {id: 3, label: HEAD, length: 0.09488169925933843, volume: 0.11452455590386626, height: 0.8673245614035089}
- {id: 4, label: LEG_A, length: 0.240107162873751, volume: 0.2653082549634274, height: 0.2640812557710065}
- {id: 5, label: ARM_A, length: 0.1773732068178313, volume: 0.09582027168234067, height: 0.6989473684210525}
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
