id: syn-1857
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.18885941531520103, volume: 0.10855548070445578,
  height: 0.7367965367965368}
- {id: 1, label: LEG_B, length: 0.25268082824095756, volume: 0.24145895486478686,
  height: 0.4576510446075664}
- {id: 2, label: BODY, length: 0.02597301686708044, volume: 0.03714753151765952, height: 0.7653679653679654}
- {id: 3, label: HEAD_UPARM, length: 0.0888503937499323, volume: 0.16418054085266096,
  height: 0.8961038961038961}
- {id: 4, label: LEG_A, length: 0.28618254134466586, volume: 0.24877297661437786,
  height: 0.26935064935064934}
- {id: 5, label: LOWBODY, length: 0.0670529472499205, volume: 0.12183620440766048,
  height: 0.6565656565656567}
- {id: 6, label: ARM_A, length: 0.0904008572322424, volume: 0.07804831103839861, height: 0.7205086580086578}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [5, 6]
