id: syn-2824
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+kick_r+knee_raised_r+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: kick_r
  left_arm_pose: knee_raised_r
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16414004900458026, volume: 0.09452213226790032,
  height: 0.7119428090832631}
- {id: 1, label: LEG_B, length: 0.23237661115322414, volume: 0.25454736620754914,
  height: 0.41103104212860303}
- {id: 2, label: HEAD, length: 0.0743473698350312, volume: 0.10924193039638314, height: 0.9077743902439025}
- {id: 3, label: BODY, length: 0.07830426446077855, volume: 0.19419619388076964, height: 0.6897018970189702}
- {id: 4, label: LEG_A, length: 0.260152126842735, volume: 0.2546525076227526, height: 0.27059364933271973}
- {id: 5, label: ARM_A, length: 0.19067957870365082, volume: 0.09283986962464513,
  height: 0.8327079424640401}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
