id: syn-2992
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 2
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_ARM, length: 0.09873261682823684, volume: 0.2318596276147422,
  height: 0.6831407787762088}
- {id: 1, label: HEAD_UPARM, length: 0.09239844100086575, volume: 0.17125124511531686,
  height: 0.9019607843137256}
- {id: 2, label: LEG_B, length: 0.28376417337616777, volume: 0.22657267642326262,
  height: 0.2775609756097561}
- {id: 3, label: ARM_A, length: 0.2000193161525313, volume: 0.10780783081756189, height: 0.8429732868757258}
- {id: 4, label: LEG_A, length: 0.2791391666059581, volume: 0.25967358823078696, height: 0.28117809479981587}
- {id: 5, label: UNLABELED, length: 0.021101413521492213, volume: 0.0006129798482874876,
  height: 0.8292682926829268}
- {id: 6, label: UNLABELED, length: 0.024844872514747898, volume: 0.0022220519500421427,
  height: 0.8365853658536586}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
