id: syn-0242
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_l+a_pose+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_l
  left_arm_pose: a_pose
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1867535154498934, volume: 0.1052383939774153, height: 0.7899305555555556}
- {id: 1, label: LEG_B, length: 0.23774549407397674, volume: 0.21769134253450437,
  height: 0.26422764227642276}
- {id: 2, label: BODY, length: 0.08955636726888294, volume: 0.22255332496863237, height: 0.6535947712418301}
- {id: 3, label: HEAD, length: 0.08119552564451399, volume: 0.11119824341279798, height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.2490951881217557, volume: 0.24937264742785445, height: 0.25966183574879215}
- {id: 5, label: ARM_A, length: 0.15565390944097712, volume: 0.09394604767879548,
  height: 0.7483333333333333}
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
