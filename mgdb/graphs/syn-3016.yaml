id: syn-3016
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.20824186296272928, volume: 0.11593220338983051,
  height: 0.8328696343402224}
- {id: 1, label: HEAD, length: 0.0769077147406062, volume: 0.11939736346516007, height: 0.9173596673596671}
- {id: 2, label: BODY_LEGS, length: 0.22315036697862176, volume: 0.5034274952919021,
  height: 0.5546018991964938}
- {id: 3, label: ARM_A, length: 0.17655425421356305, volume: 0.09612052730696799,
  height: 0.7256274131274132}
- {id: 4, label: LEG_B, length: 0.16355196311875855, volume: 0.07706214689265538,
  height: 0.1416416416416416}
- {id: 5, label: LEG_A, length: 0.15159383798572115, volume: 0.08806026365348399,
  height: 0.14345114345114343}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
