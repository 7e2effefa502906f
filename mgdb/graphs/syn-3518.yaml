id: syn-3518
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_l+t_pose+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_l
  left_arm_pose: t_pose
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.17654218327432003, volume: 0.1120309050772627, height: 0.7863217576187101}
- {id: 1, label: LEG_B, length: 0.25532879981968165, volume: 0.27360804513122394,
  height: 0.2725517454433117}
- {id: 2, label: LOWBODY, length: 0.06687295193052573, volume: 0.1479028697571744,
  height: 0.6741633199464525}
- {id: 3, label: BODY, length: 0.011343476944529184, volume: 0.011282805984792739,
  height: 0.7710843373493976}
- {id: 4, label: HEAD, length: 0.09135097086851691, volume: 0.12558253617856266, height: 0.8915662650602408}
- {id: 5, label: LEG_A, length: 0.2089981847673643, volume: 0.22890605837625705, height: 0.4576400841461082}
- {id: 6, label: ARM_A, length: 0.18956343239506213, volume: 0.10068677949472651,
  height: 0.8458449181340747}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
