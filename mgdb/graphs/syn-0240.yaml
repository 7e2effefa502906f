id: syn-0240
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r+a_pose+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
  left_arm_pose: a_pose
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.1833490840427538, volume: 0.0965463108320251, height: 0.6815068493150684}
- {id: 1, label: LEG_B, length: 0.24100536376469384, volume: 0.24583987441130295,
  height: 0.4032314717246225}
- {id: 2, label: HEAD, length: 0.08101381376803198, volume: 0.11004709576138146, height: 0.9031963470319636}
- {id: 3, label: BODY, length: 0.08328729434894816, volume: 0.2048665620094191, height: 0.6789383561643836}
- {id: 4, label: LEG_A, length: 0.2578090642158718, volume: 0.24160125588697012, height: 0.26891006551518754}
- {id: 5, label: ARM_A, length: 0.1535353798597006, volume: 0.10109890109890109, height: 0.756164383561644}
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
