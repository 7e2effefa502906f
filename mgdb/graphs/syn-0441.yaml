id: syn-0441
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24527155952119534, volume: 0.2517905102954342, height: 0.2957665903890161}
- {id: 1, label: ARM_B, length: 0.16563932734258424, volume: 0.10407341092211281,
  height: 0.8707706766917295}
- {id: 2, label: BODY, length: 0.08629005391711358, volume: 0.19986571172784243, height: 0.678453947368421}
- {id: 3, label: LEG_A, length: 0.23121294331022701, volume: 0.22952103849597136,
  height: 0.30446756425948596}
- {id: 4, label: HEAD, length: 0.0804872341623435, volume: 0.12085944494180842, height: 0.893859649122807}
- {id: 5, label: ARM_A, length: 0.14535351848918654, volume: 0.09042076991942703,
  height: 0.7280701754385965}
- {id: 6, label: UNLABELED, length: 0.016857675430075242, volume: 0.0010071620411817369,
  height: 0.5723684210526315}
- {id: 7, label: UNLABELED, length: 0.028887687827274654, volume: 0.0024619516562220233,
  height: 0.5592105263157895}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
