id: syn-2163
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.11520194032562558, volume: 0.09435087196303472,
  height: 0.6982456140350877}
- {id: 1, label: LEG_B, length: 0.2769658082016431, volume: 0.22022656133551946, height: 0.2703634085213032}
- {id: 2, label: HEAD_UPARM, length: 0.11325747487329893, volume: 0.1764793560888359,
  height: 0.8874269005847951}
- {id: 3, label: BODY, length: 0.11064202428944928, volume: 0.201818452824564, height: 0.6455108359133127}
- {id: 4, label: LEG_A, length: 0.25477614096024287, volume: 0.1992845431509912, height: 0.26973684210526316}
- {id: 5, label: ARM_A, length: 0.12915661134974019, volume: 0.10784021463705469,
  height: 0.7382271468144044}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
