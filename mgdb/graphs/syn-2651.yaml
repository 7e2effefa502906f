id: syn-2651
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.16382720970556294, volume: 0.10549474136080705,
  height: 0.7350386100386102}
- {id: 1, label: LEG_B, length: 0.2626821215454724, volume: 0.24415110538742227, height: 0.2652761457109283}
- {id: 2, label: BODY, length: 0.07896024063039059, volume: 0.17793517922300925, height: 0.6427364864864864}
- {id: 3, label: HEAD, length: 0.08921217316152608, volume: 0.11579738141232025, height: 0.8843843843843843}
- {id: 4, label: LEG_A, length: 0.24149104525148507, volume: 0.25241468126207345,
  height: 0.28349626221966656}
- {id: 5, label: ARM_A, length: 0.16382720970556292, volume: 0.10420691135436791,
  height: 0.7350386100386102}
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
