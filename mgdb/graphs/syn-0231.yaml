id: syn-0231
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+kick_r+t_pose+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: kick_r
  left_arm_pose: t_pose
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.18106595880880122, volume: 0.09609374999999998,
  height: 0.6815068493150684}
- {id: 1, label: LEG_B, length: 0.23806378655286717, volume: 0.24468749999999997,
  height: 0.4032314717246225}
- {id: 2, label: HEAD, length: 0.07998449483829956, volume: 0.11015624999999998, height: 0.9031963470319636}
- {id: 3, label: BODY, length: 0.08264287236913824, volume: 0.20406249999999998, height: 0.6789383561643836}
- {id: 4, label: LEG_A, length: 0.25466239039727495, volume: 0.24046874999999995,
  height: 0.26891006551518754}
- {id: 5, label: ARM_A, length: 0.16358049703361896, volume: 0.10453124999999998,
  height: 0.8390410958904111}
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
