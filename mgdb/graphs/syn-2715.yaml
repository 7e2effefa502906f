id: syn-2715
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17464180587088612, volume: 0.10528541226215644,
  height: 0.7350386100386102}
- {id: 1, label: LEG_B, length: 0.2800223489073998, volume: 0.25137420718816067, height: 0.2652761457109283}
- {id: 2, label: BODY, length: 0.08131230909135369, volume: 0.15517970401691333, height: 0.6427364864864864}
- {id: 3, label: HEAD_UPARM, length: 0.09510126586783997, volume: 0.1605708245243129,
  height: 0.8843843843843843}
- {id: 4, label: LEG_A, length: 0.25743240283567587, volume: 0.24270613107822409,
  height: 0.28349626221966656}
- {id: 5, label: ARM_A, length: 0.11148986742684455, volume: 0.08488372093023255,
  height: 0.6891891891891893}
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
