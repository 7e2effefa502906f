id: syn-0345
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+lunge_l+arm_on_body_l+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_A, length: 0.22744571959951632, volume: 0.14429012345679013,
  height: 0.6835401157981805}
- {id: 1, label: LEG_B, length: 0.26556511686341594, volume: 0.19413580246913578,
  height: 0.23461538461538461}
- {id: 2, label: UNLABELED, length: 0.01930205739423853, volume: 0.009567901234567902,
  height: 0.49401709401709404}
- {id: 3, label: BODY_ARM, length: 0.10733788866794848, volume: 0.24907407407407406,
  height: 0.6381410256410256}
- {id: 4, label: HEAD_UPARM, length: 0.09677293992920832, volume: 0.1560185185185185,
  height: 0.8839743589743589}
- {id: 5, label: LEG_A, length: 0.2835762775456725, volume: 0.24691358024691357, height: 0.2576312576312575}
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
