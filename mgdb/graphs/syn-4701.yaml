id: syn-4701
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1185
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1185
nodes:
- {id: 0, label: ARM_A, length: 0.20095631447531487, volume: 0.10614035087719298,
  height: 0.8705194556258388}
- {id: 1, label: BODY_LEGS, length: 0.15220946569385993, volume: 0.3859649122807018,
  height: 0.5427819720887668}
- {id: 2, label: HEAD, length: 0.08247220643776318, volume: 0.11798245614035088, height: 0.8191489361702128}
- {id: 3, label: BODY, length: 0.015490490941207639, volume: 0.011695906432748539,
  height: 0.7222222222222222}
- {id: 4, label: LEG_A, length: 0.17285583914970035, volume: 0.14269005847953217,
  height: 0.2127659574468085}
- {id: 5, label: ARM_B, length: 0.16856178048414044, volume: 0.09707602339181287,
  height: 0.8639031548055759}
- {id: 6, label: LEG_B, length: 0.20745390281801368, volume: 0.13845029239766082,
  height: 0.17280747275557864}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
