id: syn-2693
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.18352850267724047, volume: 0.10617760617760619,
  height: 0.7879129129129128}
- {id: 1, label: LEG_B, length: 0.24600827896317531, volume: 0.2437794937794938, height: 0.2652761457109283}
- {id: 2, label: BODY, length: 0.07394821082499128, volume: 0.1778206778206778, height: 0.6427364864864864}
- {id: 3, label: HEAD, length: 0.08354939823429369, volume: 0.11583011583011585, height: 0.8843843843843843}
- {id: 4, label: LEG_A, length: 0.22616231389410335, volume: 0.2512870012870013, height: 0.28349626221966656}
- {id: 5, label: ARM_A, length: 0.1868032954061958, volume: 0.10510510510510512, height: 0.7882882882882882}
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
