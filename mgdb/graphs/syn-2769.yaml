id: syn-2769
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_l+rest+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_l
  left_arm_pose: rest
  right_arm_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.2411691660654476, volume: 0.25101865751662017, height: 0.29638028050726467}
- {id: 1, label: ARM_B, length: 0.18645350620553736, volume: 0.11076560154407034,
  height: 0.8178178178178179}
- {id: 2, label: BODY, length: 0.06881535340517599, volume: 0.17274286939738367, height: 0.6916323731138546}
- {id: 3, label: LEG_A, length: 0.2471089989841391, volume: 0.2612052326828222, height: 0.2816555872111427}
- {id: 4, label: HEAD, length: 0.07748086005043371, volume: 0.11548359425262708, height: 0.9005083514887436}
- {id: 5, label: ARM_A, length: 0.1578270058839519, volume: 0.08781900064336265, height: 0.7661941777168115}
- {id: 6, label: UNLABELED, length: 0.021145109405314222, volume: 0.0009650439631138753,
  height: 0.6306584362139918}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
