id: syn-0826
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_r+head_on_shoulder_l+rest
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_A, length: 0.15797990444028356, volume: 0.1111232636990047, height: 0.7875776397515527}
- {id: 1, label: LEG_B, length: 0.26242462448184095, volume: 0.22968391118888767,
  height: 0.2679653679653679}
- {id: 2, label: BODY, length: 0.09098293479450693, volume: 0.22049655474133217, height: 0.6994397759103642}
- {id: 3, label: HEAD_UPARM, length: 0.23015616840054168, volume: 0.2126216777862846,
  height: 0.9527472527472527}
- {id: 4, label: LEG_A, length: 0.2584563678828269, volume: 0.22607459258449086, height: 0.2858304297328688}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
