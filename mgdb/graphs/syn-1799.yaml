id: syn-1799
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17626430045738795, volume: 0.10026840490797546,
  height: 0.8544401544401542}
- {id: 1, label: LEG_B, length: 0.1993461410262319, volume: 0.23773006134969324, height: 0.2974127974127973}
- {id: 2, label: BODY, length: 0.07434179026188412, volume: 0.2014953987730061, height: 0.6759406465288819}
- {id: 3, label: HEAD, length: 0.13394924437829858, volume: 0.1201111963190184, height: 0.9338303821062439}
- {id: 4, label: LEG_A, length: 0.24562125956222888, volume: 0.24166027607361962,
  height: 0.26059037761165416}
- {id: 5, label: ARM_A, length: 0.1704772643139686, volume: 0.0987346625766871, height: 0.8544401544401542}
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
