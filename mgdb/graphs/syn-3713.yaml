id: syn-3713
topology: ARM+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+legs_together+hands_on_head+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: legs_together
  left_arm_pose: hands_on_head
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.2250629178758701, volume: 0.11150431861804223, height: 0.7470588235294117}
- {id: 1, label: BODY_LEGS, length: 0.39896468321334916, volume: 0.6506717850287908,
  height: 0.348961937716263}
- {id: 2, label: HEAD_UPARM, length: 0.37597239891078077, volume: 0.23782389635316697,
  height: 0.8901220865704773}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
