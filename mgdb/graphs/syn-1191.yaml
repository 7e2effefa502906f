id: syn-1191
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r+lunge_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
  left_arm_pose: lunge_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.15549333993911094, volume: 0.11405812324929969,
  height: 0.6786133960047004}
- {id: 1, label: LEG_B, length: 0.2194470444850539, volume: 0.21586134453781508, height: 0.4092664092664094}
- {id: 2, label: BODY, length: 0.06757431356006773, volume: 0.14119397759103638, height: 0.6565315315315317}
- {id: 3, label: HEAD, length: 0.10482763148562377, volume: 0.15204831932773108, height: 0.8776671408250354}
- {id: 4, label: LEG_A, length: 0.250490205257642, volume: 0.26811974789915966, height: 0.27849588719153934}
- {id: 5, label: ARM_A, length: 0.20216746527250182, volume: 0.10871848739495797,
  height: 0.8676470588235297}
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
