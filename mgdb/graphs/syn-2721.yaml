id: syn-2721
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.11503836525621715, volume: 0.0833855145063661, height: 0.6879021879021877}
- {id: 1, label: LEG_B, length: 0.288897142002027, volume: 0.24598204967647674, height: 0.26537406972189576}
- {id: 2, label: BODY, length: 0.03868955038874998, volume: 0.02306407848048424, height: 0.7618243243243243}
- {id: 3, label: LOWBODY, length: 0.0815854184216742, volume: 0.12022542266750157,
  height: 0.6422136422136424}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.10193068189593285, volume: 0.19536631183469005,
  height: 0.8776671408250354}
- {id: 5, label: LEG_A, length: 0.2633865100385835, volume: 0.24535587560008346, height: 0.283592102741039}
- {id: 6, label: ARM_A, length: 0.11047233199681543, volume: 0.08662074723439782,
  height: 0.6885135135135134}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
