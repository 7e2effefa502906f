id: syn-0776
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+legs_together+arm_on_body_l+head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: arm_on_body_l
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_A, length: 0.28703038580588247, volume: 0.09131205673758866,
  height: 0.7932159165035877}
- {id: 1, label: BODY_LEGS, length: 0.5820384410953514, volume: 0.7677304964539008,
  height: 0.3911474443953454}
- {id: 2, label: HEAD_UPARM, length: 0.13093117309876623, volume: 0.14095744680851063,
  height: 0.9103065883887802}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
