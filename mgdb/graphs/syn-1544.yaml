id: syn-1544
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r+arms_raised+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
  left_arm_pose: arms_raised
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: LEG_B, length: 0.22943530235393442, volume: 0.2373040332306043, height: 0.3455992509363296}
- {id: 1, label: HEAD_UPARM, length: 0.26036632473110594, volume: 0.21224708562240388,
  height: 0.7909135319980458}
- {id: 2, label: BODY, length: 0.08001276271312695, volume: 0.2015275358434946, height: 0.595725930821767}
- {id: 3, label: LEG_A, length: 0.2523820695357807, volume: 0.256599222832641, height: 0.22254681647940075}
- {id: 4, label: ARM_A, length: 0.17780354066605197, volume: 0.09232212247085624,
  height: 0.8336353751359188}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
