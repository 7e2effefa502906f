id: syn-0630
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_A, length: 0.24577475111111133, volume: 0.11515151515151516,
  height: 0.825944170771757}
- {id: 1, label: BODY_LEGS, length: 0.42699831090447865, volume: 0.6662337662337662,
  height: 0.38660209846650523}
- {id: 2, label: HEAD_UPARM, length: 0.32722693798441005, volume: 0.21861471861471862,
  height: 0.9604308390022677}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
