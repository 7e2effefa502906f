id: syn-1271
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+legs_together+hands_on_hips+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: legs_together
  left_arm_pose: hands_on_hips
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.24323598152923417, volume: 0.10936263736263736,
  height: 0.7429223744292236}
- {id: 1, label: BODY, length: 0.10314562405239557, volume: 0.1738021978021978, height: 0.6721461187214611}
- {id: 2, label: BODY_LEGS, length: 0.28381210652675054, volume: 0.41819780219780217,
  height: 0.2811332503113325}
- {id: 3, label: HEAD, length: 0.11049947403832779, volume: 0.11938461538461538, height: 0.896404109589041}
- {id: 4, label: ARM_A, length: 0.259306813853292, volume: 0.17925274725274723, height: 0.7189705271897052}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 4]
