id: syn-2759
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_l+a_pose+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_l
  left_arm_pose: a_pose
  right_arm_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.2510699293571641, volume: 0.2520421324161651, height: 0.29638028050726467}
- {id: 1, label: ARM_B, length: 0.18858627815184234, volume: 0.10006448839208942,
  height: 0.8185871056241425}
- {id: 2, label: BODY, length: 0.07515591826825287, volume: 0.18239466895958728, height: 0.6977880658436214}
- {id: 3, label: HEAD, length: 0.074587276139923, volume: 0.11113499570077387, height: 0.9066358024691359}
- {id: 4, label: LEG_A, length: 0.2576412756101494, volume: 0.25827601031814273, height: 0.2816555872111427}
- {id: 5, label: ARM_A, length: 0.15295932247266836, volume: 0.09608770421324161,
  height: 0.7707231040564375}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
