id: syn-2081
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_l+head_on_shoulder_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.22453794135174193, volume: 0.2334557093099878, height: 0.30148694532256165}
- {id: 1, label: ARM_A, length: 0.20749332370908272, volume: 0.1139037936552763, height: 0.9211403184005925}
- {id: 2, label: BODY, length: 0.08815390881545755, volume: 0.20803916031252942, height: 0.6912734652460679}
- {id: 3, label: HEAD_UPARM, length: 0.20315388004065635, volume: 0.20756848347924317,
  height: 0.9423215573179524}
- {id: 4, label: LEG_A, length: 0.27666094608306147, volume: 0.2370328532429634, height: 0.2641601088118138}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
