id: syn-3482
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.11229426892326916, volume: 0.09657657657657659,
  height: 0.7236002834868888}
- {id: 1, label: LEG_B, length: 0.2777000780094925, volume: 0.23981981981981984, height: 0.40142387732749174}
- {id: 2, label: BODY, length: 0.09710813313557598, volume: 0.13381381381381383, height: 0.6633593196314671}
- {id: 3, label: HEAD_UPARM, length: 0.11024621311895319, volume: 0.19531531531531532,
  height: 0.8909321496512366}
- {id: 4, label: LEG_A, length: 0.2903570378894399, volume: 0.23321321321321323, height: 0.2664776754075124}
- {id: 5, label: ARM_A, length: 0.11229426892326913, volume: 0.10126126126126127,
  height: 0.7207654145995747}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
