id: syn-3089
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19752568797943804, volume: 0.09357630338422572,
  height: 0.6515837104072398}
- {id: 1, label: LEG_B, length: 0.2503350651725401, volume: 0.27467811158798283, height: 0.2508050089445437}
- {id: 2, label: LOWBODY, length: 0.05547511291065615, volume: 0.10814043481319918,
  height: 0.5769230769230769}
- {id: 3, label: BODY, length: 0.02638806318200924, volume: 0.025610356715682826,
  height: 0.6923076923076922}
- {id: 4, label: HEAD_UPARM, length: 0.09779384832557377, volume: 0.15401393090832338,
  height: 0.8615384615384615}
- {id: 5, label: LEG_A, length: 0.26304754795586355, volume: 0.25483712094561317,
  height: 0.245104895104895}
- {id: 6, label: ARM_A, length: 0.10943467447391911, volume: 0.08914374164497291,
  height: 0.6249084249084248}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
