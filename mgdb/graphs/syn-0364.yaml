id: syn-0364
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_r+hands_on_head+rest
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_r
  left_arm_pose: hands_on_head
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_A, length: 0.17969429273097817, volume: 0.09557796741660202,
  height: 0.7216242661448141}
- {id: 1, label: LEG_B, length: 0.24630665869546028, volume: 0.2504266873545384, height: 0.250025367833587}
- {id: 2, label: BODY, length: 0.09171231659228002, volume: 0.21923972071373157, height: 0.6578028471662638}
- {id: 3, label: HEAD_UPARM, length: 0.24972059158162116, volume: 0.21148176881303338,
  height: 0.892959541255177}
- {id: 4, label: LEG_A, length: 0.23256614039966048, volume: 0.22327385570209463,
  height: 0.26723744292237445}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
