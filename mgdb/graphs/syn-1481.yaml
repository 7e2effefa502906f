id: syn-1481
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: squat
nodes:
- {id: 0, label: ARM_C, length: 0.3079048114743711, volume: 0.18377176732123007, height: 0.7256418187442003}
- {id: 1, label: LEG_B, length: 0.2211457759625646, volume: 0.24873409904903046, height: 0.23560808234845595}
- {id: 2, label: LOWBODY, length: 0.06671331978934686, volume: 0.059034210201309126,
  height: 0.5414039512400167}
- {id: 3, label: HEAD, length: 0.023124719137111845, volume: 0.016919846856860564,
  height: 0.8333333333333335}
- {id: 4, label: LOWBODY, length: 0.018365067796906717, volume: 0.021242435469927132,
  height: 0.48497267759562845}
- {id: 5, label: LOWBODY, length: 0.06129028131249626, volume: 0.12955415586019514,
  height: 0.6233711643547709}
- {id: 6, label: HEAD, length: 0.04801859129752293, volume: 0.08311720390268, height: 0.9180327868852458}
- {id: 7, label: BODY, length: 0.029164985383173653, volume: 0.02185994812893664,
  height: 0.7923497267759564}
- {id: 8, label: LEG_A, length: 0.224272447846506, volume: 0.2357663332098308, height: 0.23560808234845595}
edges:
- [0, 5]
- [0, 7]
- [1, 4]
- [1, 8]
- [2, 4]
- [2, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 8]
- [5, 7]
- [6, 7]
