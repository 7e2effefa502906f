id: syn-3724
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_r+hands_on_hips+rest
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_r
  left_arm_pose: hands_on_hips
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.15206724146083803, volume: 0.1105140605409278, height: 0.7453132144490168}
- {id: 1, label: LEG_B, length: 0.24857053947751026, volume: 0.24347722252074752,
  height: 0.2505446623093681}
- {id: 2, label: BODY, length: 0.06684304658580778, volume: 0.1431130216729357, height: 0.6489197530864198}
- {id: 3, label: HEAD, length: 0.09809345796525809, volume: 0.12735088662009672, height: 0.8820987654320988}
- {id: 4, label: UNLABELED, length: 0.016469093658168375, volume: 0.009373693951877723,
  height: 0.5432098765432098}
- {id: 5, label: ARM_A, length: 0.20679314046981, volume: 0.16795032539256075, height: 0.7167352537722906}
- {id: 6, label: LEG_A, length: 0.2111634803826076, volume: 0.19822078930085377, height: 0.26627384960718303}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
