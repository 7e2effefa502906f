id: syn-2417
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat+knee_raised_r+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
  left_arm_pose: knee_raised_r
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.08008274832246319, volume: 0.06535299121066063,
  height: 0.6450189155107188}
- {id: 1, label: LOWARM_A, length: 0.10620235900179424, volume: 0.06471505528777999,
  height: 0.5526315789473685}
- {id: 2, label: BODY, length: 0.060294510823509256, volume: 0.03941026368018146,
  height: 0.6459016393442624}
- {id: 3, label: LEG_B, length: 0.20219094268280144, volume: 0.23809186277289482,
  height: 0.27226406734603453}
- {id: 4, label: LOWBODY, length: 0.030400931724364373, volume: 0.027076835837822517,
  height: 0.5478142076502732}
- {id: 5, label: HEAD_UPARM, length: 0.09222702913559658, volume: 0.17210093563935358,
  height: 0.859289617486339}
- {id: 6, label: LOWBODY, length: 0.0293496701326538, volume: 0.028281825914374826,
  height: 0.6352459016393442}
- {id: 7, label: LEG_A, length: 0.2125495785306756, volume: 0.2679330876098668, height: 0.2784728213977567}
- {id: 8, label: ARM_A, length: 0.1867022296461415, volume: 0.09703714204706551, height: 0.7682563338301043}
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
