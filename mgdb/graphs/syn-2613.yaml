id: syn-2613
topology: ARM*2+BODY+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.27687102463497826, volume: 0.2562706799018038, height: 0.281483325037332}
- {id: 1, label: BODY_ARM, length: 0.07934532101153934, volume: 0.17771373679154656,
  height: 0.6648882113821138}
- {id: 2, label: ARM_B, length: 0.1610139033515593, volume: 0.08730921122851958, height: 0.7391114982578398}
- {id: 3, label: LEG_A, length: 0.272396700298192, volume: 0.2371651190094994, height: 0.2809855649576904}
- {id: 4, label: BODY, length: 0.0254148312366487, volume: 0.029672323620450417, height: 0.7910569105691058}
- {id: 5, label: HEAD_UPARM, length: 0.0830271896018658, volume: 0.13512648094780658,
  height: 0.9085365853658537}
- {id: 6, label: ARM_A, length: 0.10193102986521643, volume: 0.07674244850037357,
  height: 0.7304369918699188}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
