id: syn-0804
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_r+hands_on_head+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_r
  left_arm_pose: hands_on_head
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.15549033699895962, volume: 0.08987511150758251,
  height: 0.7887387387387386}
- {id: 1, label: BODY, length: 0.014691640141774768, volume: 0.017283675289919715,
  height: 0.7687687687687688}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.26390671815459477, volume: 0.22658340767172166,
  height: 0.8929929929929931}
- {id: 3, label: LEG_B, length: 0.24779114291770032, volume: 0.24230597680642282,
  height: 0.25945945945945936}
- {id: 4, label: LOWBODY, length: 0.0799030836154509, volume: 0.20706958073148973,
  height: 0.642454954954955}
- {id: 5, label: LEG_A, length: 0.23821707817151955, volume: 0.2168822479928635, height: 0.2702702702702703}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
