id: syn-3186
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r+walk_r+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
  left_arm_pose: walk_r
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2776368480292797, volume: 0.2257001647446458,
  height: 0.8920579201404124}
- {id: 1, label: BODY, length: 0.08188063290218844, volume: 0.1917028605661225, height: 0.6565460809646856}
- {id: 2, label: LEG_B, length: 0.21348451792134454, volume: 0.2376067096001198, height: 0.40329457364341087}
- {id: 3, label: UNLABELED, length: 0.012824109051483758, volume: 0.0032948929159802303,
  height: 0.7674418604651163}
- {id: 4, label: ARM_A, length: 0.16182406745621425, volume: 0.10498726973191552,
  height: 0.6821705426356589}
- {id: 5, label: LEG_A, length: 0.25234982463948946, volume: 0.2367081024412161, height: 0.252757901013715}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
