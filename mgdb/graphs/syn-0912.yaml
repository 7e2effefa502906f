id: syn-0912
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.11881128513141315, volume: 0.09986045700331414,
  height: 0.6944444444444446}
- {id: 1, label: LEG_B, length: 0.24292379624786095, volume: 0.23155416012558866,
  height: 0.2715277777777778}
- {id: 2, label: LOWBODY, length: 0.054856636296758916, volume: 0.051630908773765916,
  height: 0.6194444444444445}
- {id: 3, label: BODY, length: 0.03928594199697231, volume: 0.039595325309611025,
  height: 0.7103174603174603}
- {id: 4, label: HEAD_UPARM, length: 0.10355200635056831, volume: 0.16945752660038374,
  height: 0.8880718954248364}
- {id: 5, label: LEG_A, length: 0.25656729282850976, volume: 0.19431362288505144,
  height: 0.24135802469135795}
- {id: 6, label: LOWBODY, length: 0.07025145872463716, volume: 0.11285539856968428,
  height: 0.5997474747474747}
- {id: 7, label: ARM_A, length: 0.11375158242327943, volume: 0.10073260073260074,
  height: 0.7391975308641976}
edges:
- [0, 3]
- [0, 4]
- [0, 7]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 7]
- [5, 6]
