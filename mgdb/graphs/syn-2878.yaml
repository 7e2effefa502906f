id: syn-2878
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+lunge_l+arm_on_body_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_A, length: 0.23718662429686768, volume: 0.15469093191088798,
  height: 0.7063313313313314}
- {id: 1, label: LEG_B, length: 0.2783221575273888, volume: 0.19684133458843217, height: 0.24722396815420064}
- {id: 2, label: BODY, length: 0.016920193636475366, volume: 0.014329045078966636,
  height: 0.5255255255255254}
- {id: 3, label: BODY_ARM, length: 0.09290870207540113, volume: 0.22654534044556007,
  height: 0.6554054054054054}
- {id: 4, label: HEAD_UPARM, length: 0.0983742600420101, volume: 0.1649409057629955,
  height: 0.8851351351351352}
- {id: 5, label: LEG_A, length: 0.27628806242185683, volume: 0.24265244221315763,
  height: 0.28378378378378394}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
