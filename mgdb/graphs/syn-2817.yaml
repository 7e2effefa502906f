id: syn-2817
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: LEG_B, length: 0.26956190989695866, volume: 0.27978453738910014,
  height: 0.2767238783498946}
- {id: 1, label: ARM_B, length: 0.1931909395057426, volume: 0.10149978876214619, height: 0.790650406504065}
- {id: 2, label: BODY, length: 0.07199968426070602, volume: 0.17057456696239967, height: 0.7014735772357724}
- {id: 3, label: HEAD, length: 0.07715142774252834, volume: 0.10942120828052389, height: 0.9077743902439025}
- {id: 4, label: LEG_A, length: 0.22393416458760326, volume: 0.2440853400929447, height: 0.4556458897922311}
- {id: 5, label: ARM_A, length: 0.164161874006461, volume: 0.0946345585128855, height: 0.7119428090832631}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
