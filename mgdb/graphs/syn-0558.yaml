id: syn-0558
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
nodes:
- {id: 0, label: UNLABELED, length: 0.026826944571747894, volume: 0.0033029612756264237,
  height: 0.8474178403755869}
- {id: 1, label: ARM_B, length: 0.14434617616096657, volume: 0.09567198177676538,
  height: 0.8547838756677998}
- {id: 2, label: UNLABELED, length: 0.016171344517030322, volume: 0.0012528473804100228,
  height: 0.8556338028169014}
- {id: 3, label: LEG_B, length: 0.2264842720613339, volume: 0.25068337129840546, height: 0.2837878333832783}
- {id: 4, label: BODY, length: 0.060396008962030893, volume: 0.1714123006833713, height: 0.677139761646804}
- {id: 5, label: HEAD, length: 0.10871546811637335, volume: 0.1365603644646925, height: 0.9179424372320879}
- {id: 6, label: LEG_A, length: 0.22971532036077244, volume: 0.2387243735763098, height: 0.28348816302067714}
- {id: 7, label: ARM_A, length: 0.14434617616096654, volume: 0.09840546697038725,
  height: 0.8542982030111707}
- {id: 8, label: UNLABELED, length: 0.016171344517030332, volume: 0.0012528473804100228,
  height: 0.8556338028169014}
- {id: 9, label: UNLABELED, length: 0.026826944571747887, volume: 0.002733485193621868,
  height: 0.8474178403755869}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
