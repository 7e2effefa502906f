id: syn-1772
topology: ARM+BODY+BODY_ARM+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 1
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_ARM, length: 0.17526395281644772, volume: 0.17880856635181894,
  height: 0.7623441800226647}
- {id: 1, label: LEG_B, length: 0.23036772061882196, volume: 0.20349761526232113,
  height: 0.28408972352634326}
- {id: 2, label: HEAD, length: 0.06481916362499475, volume: 0.11138127747124286, height: 0.9351259069568928}
- {id: 3, label: BODY, length: 0.013974040218834837, volume: 0.010100065463387263,
  height: 0.8466353677621282}
- {id: 4, label: LOWBODY, length: 0.07689142651846204, volume: 0.13354531001589823,
  height: 0.7311424100156494}
- {id: 5, label: LEG_A, length: 0.23945499050685423, volume: 0.19489385579350976,
  height: 0.289906103286385}
- {id: 6, label: LOWARM_A, length: 0.12543099571006763, volume: 0.09379968203497614,
  height: 0.7234518220433713}
- {id: 7, label: ARM_A, length: 0.05448511804481348, volume: 0.05985223978303563,
  height: 0.8851899274434485}
- {id: 8, label: LOWBODY, length: 0.019312591940703196, volume: 0.014121387823809969,
  height: 0.8450704225352113}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 5]
- [0, 6]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 7]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
