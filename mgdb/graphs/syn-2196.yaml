id: syn-2196
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.17231121795458182, volume: 0.10968811209883984,
  height: 0.740495137046861}
- {id: 1, label: LEG_B, length: 0.24801065892929078, volume: 0.24355883682386623,
  height: 0.40394790394790386}
- {id: 2, label: BODY, length: 0.07581107773564748, volume: 0.17259303902365528, height: 0.666951566951567}
- {id: 3, label: HEAD, length: 0.091244055419548, volume: 0.12889859876450205, height: 0.8903133903133903}
- {id: 4, label: ARM_A, length: 0.17231121795458187, volume: 0.1081060720204912, height: 0.740495137046861}
- {id: 5, label: LEG_A, length: 0.24031177200634996, volume: 0.2371553412686455, height: 0.2701400254591743}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
