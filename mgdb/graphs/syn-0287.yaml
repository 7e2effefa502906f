id: syn-0287
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_l+walk_r+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_l
  left_arm_pose: walk_r
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.19052359173820405, volume: 0.09970583681684472,
  height: 0.7899305555555556}
- {id: 1, label: LEG_B, length: 0.2503745710524554, volume: 0.2488001238581824, height: 0.27116402116402116}
- {id: 2, label: BODY, length: 0.08356366299842354, volume: 0.1995664963616659, height: 0.6605902777777778}
- {id: 3, label: HEAD, length: 0.08289719327657954, volume: 0.114723641430562, height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.25274317438761285, volume: 0.2350209010682768, height: 0.2537037037037036}
- {id: 5, label: ARM_A, length: 0.13989780654672446, volume: 0.10218300046446818,
  height: 0.7165404040404042}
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
