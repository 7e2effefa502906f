id: syn-3711
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+kick_r+hands_on_head+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: kick_r
  left_arm_pose: hands_on_head
  right_arm_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.024524928373378763, volume: 0.002497918401332223,
  height: 0.5529411764705883}
- {id: 1, label: ARM_B, length: 0.12116990571884975, volume: 0.09741881765195672,
  height: 0.6815508021390374}
- {id: 2, label: UNLABELED, length: 0.014921171582735168, volume: 0.000535268228856905,
  height: 0.5764705882352941}
- {id: 3, label: LEG_B, length: 0.21178626618909413, volume: 0.215118353752825, height: 0.37980392156862747}
- {id: 4, label: HEAD_UPARM, length: 0.17444842842053188, volume: 0.1609373141429761,
  height: 0.9242016806722688}
- {id: 5, label: BODY, length: 0.07705137442838443, volume: 0.15802307600808851, height: 0.6535539215686275}
- {id: 6, label: LEG_A, length: 0.2433342551443888, volume: 0.2681099084096586, height: 0.26591251885369527}
- {id: 7, label: ARM_A, length: 0.10272688989609544, volume: 0.0943261567741168, height: 0.8356209150326798}
- {id: 8, label: UNLABELED, length: 0.030036780246541713, volume: 0.003033186630189128,
  height: 0.9235294117647059}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 7]
- [7, 8]
