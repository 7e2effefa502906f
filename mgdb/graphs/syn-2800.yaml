id: syn-2800
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+legs_together+walk_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: legs_together
  left_arm_pose: walk_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.028599957375618993, volume: 0.0005070479667376534,
  height: 0.7961847389558234}
- {id: 1, label: ARM_B, length: 0.2228177168817511, volume: 0.09562924652672143, height: 0.823942830144106}
- {id: 2, label: BODY_LEGS, length: 0.4078446392018123, volume: 0.722137714227766,
  height: 0.3696213425129088}
- {id: 3, label: HEAD, length: 0.09950392631565386, volume: 0.10262650846770104, height: 0.9085090361445785}
- {id: 4, label: ARM_A, length: 0.2412337602251636, volume: 0.07909948281107393, height: 0.6796901893287437}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
