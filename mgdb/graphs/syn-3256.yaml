id: syn-3256
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together+upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.26220653704193064, volume: 0.09206893978959935,
  height: 0.8235772357723578}
- {id: 1, label: BODY, length: 0.0366410297007447, volume: 0.040214877266283665, height: 0.7455284552845529}
- {id: 2, label: HEAD_UPARM, length: 0.14037743356000415, volume: 0.1798104901887637,
  height: 0.8900299529311084}
- {id: 3, label: BODY_LEGS, length: 0.42798652682307, volume: 0.6160561068417518,
  height: 0.3481510621557829}
- {id: 4, label: ARM_A, length: 0.1327884728742505, volume: 0.07184958591360142, height: 0.7105263157894736}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
