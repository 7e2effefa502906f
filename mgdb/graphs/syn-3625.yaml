id: syn-3625
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c4
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LOWARM_A, length: 0.08474599304921061, volume: 0.024410723924908534,
  height: 0.5601531751941282}
- {id: 1, label: ARM_B, length: 0.0674260273855495, volume: 0.07029328855035087, height: 0.727202273314389}
- {id: 2, label: UNLABELED, length: 0.03212053748550788, volume: 0.005517903196785221,
  height: 0.6208559373116334}
- {id: 3, label: LEG_B, length: 0.03491176115165046, volume: 0.01895279793678402,
  height: 0.5942478257125635}
- {id: 4, label: UNLABELED, length: 0.021212994749835318, volume: 0.008036945960534997,
  height: 0.6306509945750451}
- {id: 5, label: LOWBODY, length: 0.03084256195006871, volume: 0.04120434234990703,
  height: 0.6123417721518988}
- {id: 6, label: LEG_A, length: 0.13767048835519194, volume: 0.10028189288070533,
  height: 0.3718354430379746}
- {id: 7, label: LEG_B, length: 0.0177895646080937, volume: 0.023870929046962152,
  height: 0.5263713080168776}
- {id: 8, label: LEG_A, length: 0.029621195997467042, volume: 0.04114436514124632,
  height: 0.5703234880450069}
- {id: 9, label: BODY, length: 0.022316458544173873, volume: 0.017573322137587718,
  height: 0.7848101265822784}
- {id: 10, label: HEAD_UPARM, length: 0.06908041273814758, volume: 0.14922329514784383,
  height: 0.9050632911392404}
- {id: 11, label: LOWBODY, length: 0.058580376387960056, volume: 0.11809512385293587,
  height: 0.6888185654008437}
- {id: 12, label: LEG_A, length: 0.21070679895041858, volume: 0.27067714268577936,
  height: 0.28627069133398236}
- {id: 13, label: ARM_A, length: 0.1388208512186115, volume: 0.10687938583338331,
  height: 0.856664184661206}
- {id: 14, label: UNLABELED, length: 0.01635407872008564, volume: 0.0007797037125892161,
  height: 0.8639240506329112}
- {id: 15, label: UNLABELED, length: 0.027799898708027487, volume: 0.003058837641696155,
  height: 0.860759493670886}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [0, 7]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 9]
- [1, 10]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 5]
- [5, 8]
- [5, 11]
- [5, 12]
- [6, 7]
- [7, 8]
- [8, 11]
- [8, 12]
- [9, 10]
- [9, 11]
- [9, 13]
- [11, 12]
- [11, 13]
- [13, 14]
- [13, 15]
- [14, 15]
