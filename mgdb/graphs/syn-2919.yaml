id: syn-2919
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l+hands_on_hips+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_hips
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: LEG_A, length: 0.24979505526868384, volume: 0.25788795878943976,
  height: 0.2706703482129161}
- {id: 1, label: BODY, length: 0.06888543445993776, volume: 0.17471560420691135, height: 0.6894690040650407}
- {id: 2, label: ARM_B, length: 0.20238088372289836, volume: 0.10409959218716462,
  height: 0.8831796549672813}
- {id: 3, label: HEAD, length: 0.07652680912264018, volume: 0.11086069972097015, height: 0.9019010043041609}
- {id: 4, label: LEG_A, length: 0.016472262209380414, volume: 0.016956428418115475,
  height: 0.5772357723577236}
- {id: 5, label: ARM_A, length: 0.18179935574140227, volume: 0.13811976819059885,
  height: 0.739808362369338}
- {id: 6, label: LEG_B, length: 0.20414019947505713, volume: 0.19735994848679975,
  height: 0.4509423503325941}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
