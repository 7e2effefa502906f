id: syn-1186
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+lunge_l+kick_r+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: lunge_l
  left_arm_pose: kick_r
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.16816772183561682, volume: 0.1041974450334579, height: 0.6356150283067421}
- {id: 1, label: BODY, length: 0.08469068757774267, volume: 0.19440340662205613, height: 0.650186567164179}
- {id: 2, label: HEAD, length: 0.07543155649851625, volume: 0.12383766403059009, height: 0.8945273631840797}
- {id: 3, label: LEG_B, length: 0.25974513672893085, volume: 0.252802641870166, height: 0.2672005824535857}
- {id: 4, label: ARM_A, length: 0.16972689333527852, volume: 0.10663074650212914,
  height: 0.7992296581608088}
- {id: 5, label: LEG_A, length: 0.24223800402391485, volume: 0.2181280959416008, height: 0.28139788860575166}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
