id: syn-0049
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24453715391760467, volume: 0.22847836202885066,
  height: 0.2889399158055874}
- {id: 1, label: LOWBODY, length: 0.08043631126707085, volume: 0.1906313013804871,
  height: 0.6499644633972991}
- {id: 2, label: ARM_B, length: 0.13403076540960762, volume: 0.08500077555452148,
  height: 0.7105775470473716}
- {id: 3, label: LEG_A, length: 0.25725685356729616, volume: 0.24414456336280443,
  height: 0.2565081568899687}
- {id: 4, label: BODY, length: 0.01811294101854129, volume: 0.017527532185512645,
  height: 0.7823383084577114}
- {id: 5, label: HEAD, length: 0.07752851687014053, volume: 0.11183496199782846, height: 0.9029850746268656}
- {id: 6, label: ARM_A, length: 0.18809745794973892, volume: 0.12238250348999535,
  height: 0.6640236318407959}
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
