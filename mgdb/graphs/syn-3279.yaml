id: syn-3279
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l+hands_on_hips+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_hips
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1880722207876652, volume: 0.10679908326967151, height: 0.8453608247422679}
- {id: 1, label: LEG_A, length: 0.24945282287360673, volume: 0.26417112299465245,
  height: 0.23444062619320344}
- {id: 2, label: BODY, length: 0.07137982984198003, volume: 0.15699006875477467, height: 0.5882352941176472}
- {id: 3, label: HEAD, length: 0.07657932270913573, volume: 0.11703590527119939, height: 0.7725894481503942}
- {id: 4, label: LEG_A, length: 0.02159170888366466, volume: 0.021313980137509552,
  height: 0.49690721649484537}
- {id: 5, label: ARM_A, length: 0.19575328195697644, volume: 0.15362872421695953,
  height: 0.6379970544918998}
- {id: 6, label: LEG_B, length: 0.1971708129469713, volume: 0.18006111535523303, height: 0.3912616593028963}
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
