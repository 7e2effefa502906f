id: syn-1776
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.20958407033762522, volume: 0.11161731207289295,
  height: 0.83029689608637}
- {id: 1, label: LEG_B, length: 0.14572202385415928, volume: 0.07545558086560365,
  height: 0.1547958214624881}
- {id: 2, label: BODY_LEGS, length: 0.1887001698836437, volume: 0.5139521640091117,
  height: 0.5384615384615383}
- {id: 3, label: BODY, length: 0.028996428695686388, volume: 0.03369400151860289,
  height: 0.7837606837606836}
- {id: 4, label: LEG_A, length: 0.154728457990961, volume: 0.07270311313591496, height: 0.15705128205128205}
- {id: 5, label: HEAD, length: 0.07332400797968561, volume: 0.11294608959757026, height: 0.9035409035409033}
- {id: 6, label: ARM_A, length: 0.19894484125823894, volume: 0.07963173880030373,
  height: 0.9286073403720463}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
