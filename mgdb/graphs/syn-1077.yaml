id: syn-1077
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+legs_together+a_pose+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: legs_together
  left_arm_pose: a_pose
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.238013010327256, volume: 0.10688309384424341, height: 0.8095034246575342}
- {id: 1, label: BODY_LEGS, length: 0.3744848760528433, volume: 0.6498137307078234,
  height: 0.3701033405431386}
- {id: 2, label: UNLABELED, length: 0.019095275786608, volume: 0.005942877417065817,
  height: 0.7671232876712328}
- {id: 3, label: HEAD, length: 0.12107659279815486, volume: 0.1338477913783928, height: 0.8904109589041096}
- {id: 4, label: ARM_A, length: 0.247330245035138, volume: 0.10351250665247476, height: 0.7214611872146119}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
