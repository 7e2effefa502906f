id: syn-2360
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat+arms_forward+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
  left_arm_pose: arms_forward
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.08298066823781167, volume: 0.06548295454545455,
  height: 0.6450189155107188}
- {id: 1, label: LOWARM_A, length: 0.10984259459002164, volume: 0.06441761363636364,
  height: 0.5532786885245902}
- {id: 2, label: BODY, length: 0.06247636231289717, volume: 0.03963068181818182, height: 0.6459016393442624}
- {id: 3, label: LEG_B, length: 0.20950753922547058, volume: 0.23629261363636364,
  height: 0.27226406734603453}
- {id: 4, label: LOWBODY, length: 0.03150103714450355, volume: 0.02911931818181818,
  height: 0.5478142076502732}
- {id: 5, label: HEAD_UPARM, length: 0.09556440890919388, volume: 0.17151988636363638,
  height: 0.859289617486339}
- {id: 6, label: LOWBODY, length: 0.0304117340024382, volume: 0.028480113636363633,
  height: 0.6352459016393442}
- {id: 7, label: LEG_A, length: 0.22044388199337836, volume: 0.265625, height: 0.2818411097099622}
- {id: 8, label: ARM_A, length: 0.15727177358428499, volume: 0.09943181818181818,
  height: 0.796903460837887}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [0, 8]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 7]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 7]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
