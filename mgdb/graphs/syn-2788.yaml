id: syn-2788
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+legs_together+arms_forward+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: legs_together
  left_arm_pose: arms_forward
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.028792274733710845, volume: 0.0005118231139318252,
  height: 0.7961847389558234}
- {id: 1, label: ARM_B, length: 0.22268530756817193, volume: 0.086088647763333, height: 0.8237656508386488}
- {id: 2, label: BODY_LEGS, length: 0.41049460187152154, volume: 0.725765175555328,
  height: 0.36953528399311525}
- {id: 3, label: HEAD, length: 0.10038773601227848, volume: 0.10359299825980141, height: 0.9029057406094968}
- {id: 4, label: ARM_A, length: 0.23764007981431715, volume: 0.08404135530760569,
  height: 0.8427556379363607}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
