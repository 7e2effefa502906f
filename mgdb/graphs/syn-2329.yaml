id: syn-2329
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_l+a_pose+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_l
  left_arm_pose: a_pose
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.191920282206421, volume: 0.1118723180004517, height: 0.800986842105263}
- {id: 1, label: LEG_B, length: 0.2394034815854823, volume: 0.2374463600090341, height: 0.28289473684210525}
- {id: 2, label: BODY, length: 0.07499203403424001, volume: 0.18715651584732362, height: 0.6657072368421052}
- {id: 3, label: HEAD, length: 0.08029792452451838, volume: 0.12602574719566362, height: 0.9000822368421053}
- {id: 4, label: LEG_A, length: 0.24415442811111088, volume: 0.23993073853798086,
  height: 0.2673572228443448}
- {id: 5, label: ARM_A, length: 0.16923184953822734, volume: 0.09756832040954604,
  height: 0.7366152450090744}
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
