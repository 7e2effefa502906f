id: syn-3528
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_l+a_pose+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_l
  left_arm_pose: a_pose
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.021077652220184876, volume: 0.0013832922355205388,
  height: 0.7111111111111111}
- {id: 1, label: UNLABELED, length: 0.01571690769505406, volume: 0.0008420039694472845,
  height: 0.7191358024691358}
- {id: 2, label: ARM_B, length: 0.18614822363009462, volume: 0.11102423768569195,
  height: 0.7920142364586811}
- {id: 3, label: LEG_B, length: 0.2153808403629761, volume: 0.23930955674505322, height: 0.27858293075684387}
- {id: 4, label: LOWBODY, length: 0.06856690480454998, volume: 0.17477596680098637,
  height: 0.6486625514403292}
- {id: 5, label: BODY, length: 0.014406141766775267, volume: 0.015516930294099958,
  height: 0.7654320987654322}
- {id: 6, label: LEG_A, length: 0.2288929054743361, volume: 0.23979070187045168, height: 0.2505446623093681}
- {id: 7, label: HEAD, length: 0.08782100217797739, volume: 0.12323329524267758, height: 0.8946044810242342}
- {id: 8, label: ARM_A, length: 0.16198942186805151, volume: 0.09412401515607145,
  height: 0.7193681136333466}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
