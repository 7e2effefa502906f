id: syn-0714
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+legs_together+knee_raised_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: legs_together
  left_arm_pose: knee_raised_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.24378408487250164, volume: 0.09934727292842128,
  height: 0.8244863013698629}
- {id: 1, label: BODY_LEGS, length: 0.4255511674328297, volume: 0.6869122690563115,
  height: 0.3773972602739726}
- {id: 2, label: UNLABELED, length: 0.021862976635281958, volume: 0.009182431684920897,
  height: 0.7960426179604261}
- {id: 3, label: HEAD, length: 0.10128508558125475, volume: 0.1136187631375152, height: 0.9103065883887802}
- {id: 4, label: ARM_A, length: 0.20751668547813182, volume: 0.09093926319283106,
  height: 0.7705936073059361}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
