id: syn-2283
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.2118825952199852, volume: 0.11466519962276013, height: 0.7374847374847374}
- {id: 1, label: LOWARM_A, length: 0.09149769270460753, volume: 0.1764382269726501,
  height: 0.6672364672364672}
- {id: 2, label: LEG_B, length: 0.30351022559836216, volume: 0.2588808550770198, height: 0.2764423076923077}
- {id: 3, label: HEAD_UPARM, length: 0.12420615160859265, volume: 0.20866079849104052,
  height: 0.8843904633378318}
- {id: 4, label: LEG_A, length: 0.2689033348684524, volume: 0.24135491983652937, height: 0.4682692307692307}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
