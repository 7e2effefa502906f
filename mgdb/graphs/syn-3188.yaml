id: syn-3188
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+legs_together+walk_r+head_on_shoulder_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: legs_together
  left_arm_pose: walk_r
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: BODY_LEGS, length: 0.4326805715941428, volume: 0.6819424939019885,
  height: 0.3785948307244267}
- {id: 1, label: ARM_B, length: 0.2510552689082014, volume: 0.0939463374972282, height: 0.7923133776792314}
- {id: 2, label: UNLABELED, length: 0.02201667793713303, volume: 0.00931332692734127,
  height: 0.7926829268292683}
- {id: 3, label: HEAD, length: 0.11234366482819527, volume: 0.1190775371424348, height: 0.9024390243902439}
- {id: 4, label: ARM_A, length: 0.18190381673232733, volume: 0.09572030453100748,
  height: 0.7179878048780488}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
