id: syn-0739
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.17957382733519983, volume: 0.15177492032091439,
  height: 0.7087236533957845}
- {id: 1, label: HEAD, length: 0.08003223132819182, volume: 0.12363996043521266, height: 0.8934426229508196}
- {id: 2, label: BODY, length: 0.025641019175336278, volume: 0.03483899329596659,
  height: 0.7459016393442622}
- {id: 3, label: LOWBODY, length: 0.05535206723605787, volume: 0.11286954610396747,
  height: 0.6366120218579234}
- {id: 4, label: LEG_B, length: 0.2252832120236847, volume: 0.2138696560061545, height: 0.2634027470093044}
- {id: 5, label: ARM_A, length: 0.19956501692964634, volume: 0.12320035168699858,
  height: 0.8267611874169251}
- {id: 6, label: LEG_A, length: 0.2345526259718831, volume: 0.2398065721507858, height: 0.26969212315073965}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
