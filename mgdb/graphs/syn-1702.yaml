id: syn-1702
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.1094840249720318, volume: 0.09153018249883015, height: 0.7133307868601987}
- {id: 1, label: LEG_B, length: 0.2820495619599918, volume: 0.24698175011698645, height: 0.26785714285714285}
- {id: 2, label: LOWBODY, length: 0.04909130312119374, volume: 0.039962564342536276,
  height: 0.622077922077922}
- {id: 3, label: BODY, length: 0.03362445397306622, volume: 0.02049602246139448, height: 0.6897031539888682}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.11196885568695895, volume: 0.2351895180159102,
  height: 0.875811688311688}
- {id: 5, label: LOWBODY, length: 0.03272753541412915, volume: 0.047356106691623774,
  height: 0.6103896103896103}
- {id: 6, label: LEG_A, length: 0.2820495619599918, volume: 0.2365933551708002, height: 0.26785714285714285}
- {id: 7, label: ARM_A, length: 0.09900470291263644, volume: 0.08189050070191858,
  height: 0.7106060606060608}
edges:
- [0, 3]
- [0, 4]
- [0, 7]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 7]
- [5, 6]
