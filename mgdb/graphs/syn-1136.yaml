id: syn-1136
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+legs_together+walk_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: legs_together
  left_arm_pose: walk_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.24263358181971945, volume: 0.1041155866900175, height: 0.8095034246575342}
- {id: 1, label: BODY_LEGS, length: 0.3868802784538469, volume: 0.6501751313485113,
  height: 0.3701033405431386}
- {id: 2, label: UNLABELED, length: 0.02256344393861848, volume: 0.008493870402802101,
  height: 0.7686453576864536}
- {id: 3, label: HEAD, length: 0.12038246547104232, volume: 0.132661996497373, height: 0.896689497716895}
- {id: 4, label: ARM_A, length: 0.22754023031677284, volume: 0.10455341506129597,
  height: 0.6704174820613177}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
