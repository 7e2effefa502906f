id: syn-3709
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_r+hands_on_head+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_head
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: UNLABELED, length: 0.04241510767303107, volume: 0.0017185294298164857,
  height: 0.8089635854341737}
- {id: 1, label: ARM_B, length: 0.15848272541963798, volume: 0.10028846744000491,
  height: 0.8200980392156862}
- {id: 2, label: LEG_B, length: 0.19555736315641434, volume: 0.22310194562081878,
  height: 0.4467787114845938}
- {id: 3, label: BODY, length: 0.06994540049569423, volume: 0.1537470079175106, height: 0.6536764705882353}
- {id: 4, label: HEAD_UPARM, length: 0.16824110556796393, volume: 0.15479040078561346,
  height: 0.9199346405228757}
- {id: 5, label: LEG_A, length: 0.23700255723508828, volume: 0.2728165469833671, height: 0.2660633484162895}
- {id: 6, label: ARM_A, length: 0.09904180494726726, volume: 0.090468299269625, height: 0.835294117647059}
- {id: 7, label: UNLABELED, length: 0.029313935504902952, volume: 0.0030688025532437245,
  height: 0.9235294117647059}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [6, 7]
