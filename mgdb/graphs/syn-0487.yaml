id: syn-0487
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c4
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 2
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.09822218752229854, volume: 0.0902039949001275, height: 0.8215020576131687}
- {id: 1, label: HEAD, length: 0.04481227758951612, volume: 0.10082872928176795, height: 0.9305555555555555}
- {id: 2, label: LOWBODY, length: 0.0892881791083581, volume: 0.17998300042498935,
  height: 0.6687242798353911}
- {id: 3, label: BODY, length: 0.05924980825563207, volume: 0.020505737356566085,
  height: 0.9097222222222223}
- {id: 4, label: LEG_B, length: 0.20629420408069066, volume: 0.22354441138971526,
  height: 0.271780303030303}
- {id: 5, label: LOWBODY, length: 0.02722611558034117, volume: 0.03856778580535486,
  height: 0.8311728395061728}
- {id: 6, label: LEG_A, length: 0.20147089871568155, volume: 0.22173820654483636,
  height: 0.3522727272727272}
- {id: 7, label: LOWBODY, length: 0.06415135747991431, volume: 0.040692732681682955,
  height: 0.8081790123456789}
- {id: 8, label: ARM_A, length: 0.06613653896595542, volume: 0.05471738206544836,
  height: 0.8455075445816187}
- {id: 9, label: LOWARM_B, length: 0.05561499563767082, volume: 0.01317467063323417,
  height: 0.9015151515151515}
- {id: 10, label: UNLABELED, length: 0.021503716290580323, volume: 0.001487462813429664,
  height: 0.9097222222222223}
- {id: 11, label: UNLABELED, length: 0.022612595119682805, volume: 0.002974925626859328,
  height: 0.9222222222222223}
- {id: 12, label: LOWARM_A, length: 0.0434171256536779, volume: 0.011580960475988101,
  height: 0.883101851851852}
edges:
- [0, 2]
- [0, 5]
- [0, 7]
- [0, 8]
- [0, 9]
- [0, 10]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 5]
- [2, 6]
- [2, 7]
- [2, 8]
- [3, 5]
- [3, 10]
- [3, 11]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
- [7, 12]
- [8, 12]
- [9, 10]
- [9, 11]
- [9, 12]
- [10, 11]
- [11, 12]
