id: syn-0577
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.15985828204898964, volume: 0.1009071564564901, height: 0.6212669683257918}
- {id: 1, label: LOWBODY, length: 0.08137324757841034, volume: 0.18277522678911412,
  height: 0.5817927170868347}
- {id: 2, label: BODY, length: 0.026569081449371788, volume: 0.03035054317392765,
  height: 0.6768627450980391}
- {id: 3, label: HEAD, length: 0.08106731959964972, volume: 0.11266659200358384, height: 0.7761689291101056}
- {id: 4, label: LEG_B, length: 0.22838872688272244, volume: 0.23328480232948817,
  height: 0.34636989931107576}
- {id: 5, label: ARM_A, length: 0.16511500687439626, volume: 0.08007615634449547,
  height: 0.8527903469079938}
- {id: 6, label: LEG_A, length: 0.25762833556645975, volume: 0.2599395229029007, height: 0.23103154305200327}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
