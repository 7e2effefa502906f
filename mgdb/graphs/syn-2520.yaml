id: syn-2520
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.12918318604109671, volume: 0.11204900276387539,
  height: 0.7063492063492064}
- {id: 1, label: LEG_B, length: 0.24312923617423168, volume: 0.24202584596997087,
  height: 0.39967948717948715}
- {id: 2, label: BODY, length: 0.06574704420483705, volume: 0.11563457085231942, height: 0.6676528599605521}
- {id: 3, label: HEAD, length: 0.09714736221591454, volume: 0.14461791290057516, height: 0.8839406207827261}
- {id: 4, label: UNLABELED, length: 0.013799469705675188, volume: 0.0031373720773885108,
  height: 0.5769230769230769}
- {id: 5, label: ARM_A, length: 0.21501720415827982, volume: 0.16142526331515647,
  height: 0.7262443438914028}
- {id: 6, label: LEG_A, length: 0.23597649749996513, volume: 0.22111003212071412,
  height: 0.27004909983633385}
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
- [4, 5]
- [4, 6]
- [5, 6]
