id: syn-3161
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+legs_together+arm_raised_l+head_on_shoulder_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: legs_together
  left_arm_pose: arm_raised_l
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.2393452385278677, volume: 0.10497730823599433, height: 0.6697998787143723}
- {id: 1, label: BODY_LEGS, length: 0.39319412124250136, volume: 0.681943307789599,
  height: 0.32004923834436066}
- {id: 2, label: UNLABELED, length: 0.015159882576589146, volume: 0.004835949706123056,
  height: 0.6701030927835052}
- {id: 3, label: HEAD, length: 0.10470514585158992, volume: 0.11338442080202364, height: 0.7628865979381444}
- {id: 4, label: ARM_A, length: 0.2475956118014518, volume: 0.09485901346625995, height: 0.8444771723122237}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
