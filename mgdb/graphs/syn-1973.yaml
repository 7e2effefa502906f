id: syn-1973
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l+knee_raised_r+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
  left_arm_pose: knee_raised_r
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.17028265241297402, volume: 0.1063003315963998, height: 0.6770186335403728}
- {id: 1, label: LEG_B, length: 0.2554547840153532, volume: 0.2552344860255803, height: 0.25615366919714744}
- {id: 2, label: BODY, length: 0.07857479344893108, volume: 0.19365229748934154, height: 0.6380032206119164}
- {id: 3, label: HEAD, length: 0.08856776110724039, volume: 0.1221222169587873, height: 0.8832054560954818}
- {id: 4, label: ARM_A, length: 0.16239369842395227, volume: 0.0936049265750829, height: 0.8043478260869567}
- {id: 5, label: LEG_A, length: 0.2447263105915492, volume: 0.22908574135480814, height: 0.2734069473199908}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
