id: syn-1656
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l+hands_on_head+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
  left_arm_pose: hands_on_head
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.18253517556038074, volume: 0.09119914916245678,
  height: 0.6332885304659499}
- {id: 1, label: BODY, length: 0.08042849723333244, volume: 0.2170965168838075, height: 0.6262254901960785}
- {id: 2, label: LEG_B, length: 0.24708353590709803, volume: 0.24714171762829035,
  height: 0.25599747474747475}
- {id: 3, label: HEAD_UPARM, length: 0.2596907243017123, volume: 0.2141717628290348,
  height: 0.8829787234042552}
- {id: 4, label: LEG_A, length: 0.23026206699747653, volume: 0.23039085349641053,
  height: 0.2774547803617571}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
