id: syn-1278
topology: ARM+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l+hands_on_hips+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
  left_arm_pose: hands_on_hips
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.2530252133138999, volume: 0.2298860497237569,
  height: 0.8911433172302737}
- {id: 1, label: BODY, length: 0.07992452577062091, volume: 0.1761049723756906, height: 0.6313405797101449}
- {id: 2, label: LEG_B, length: 0.24832522586597117, volume: 0.2466332872928177, height: 0.2594556380346412}
- {id: 3, label: ARM_A, length: 0.18713722624546128, volume: 0.16203383977900554,
  height: 0.694249649368864}
- {id: 4, label: UNLABELED, length: 0.01228665518741947, volume: 0.00604281767955801,
  height: 0.5120772946859903}
- {id: 5, label: LEG_A, length: 0.21930115361662753, volume: 0.17929903314917126,
  height: 0.2601263470828688}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
