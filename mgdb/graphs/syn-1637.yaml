id: syn-1637
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r+upper_arm_on_body_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.17563834233853595, volume: 0.09626719056974459,
  height: 0.7010073260073261}
- {id: 1, label: LEG_B, length: 0.2504635118686976, volume: 0.24505566470203013, height: 0.3983739837398374}
- {id: 2, label: BODY, length: 0.020088206404959886, volume: 0.01990831696136215,
  height: 0.7756410256410255}
- {id: 3, label: HEAD_UPARM, length: 0.09099090964569635, volume: 0.13831041257367385,
  height: 0.8974358974358974}
- {id: 4, label: LOWBODY, length: 0.0788674674329611, volume: 0.1652914210870989,
  height: 0.6602564102564102}
- {id: 5, label: LEG_A, length: 0.271823865159892, volume: 0.2409954158480681, height: 0.25384615384615383}
- {id: 6, label: ARM_A, length: 0.11212769714925719, volume: 0.09417157825802226,
  height: 0.7070512820512822}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
