id: syn-0896
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.025006517507160014, volume: 0.002680725583057815,
  height: 0.6825396825396824}
- {id: 1, label: ARM_A, length: 0.13796317312388995, volume: 0.09230631757662408,
  height: 0.7606349206349206}
- {id: 2, label: UNLABELED, length: 0.015450819054905085, volume: 0.0008042176749173445,
  height: 0.6984126984126984}
- {id: 3, label: HEAD, length: 0.0973182185823748, volume: 0.11893485836833172, height: 0.9084967320261437}
- {id: 4, label: BODY, length: 0.07199244005477275, volume: 0.17469395049593425, height: 0.6518518518518518}
- {id: 5, label: UNLABELED, length: 0.030300625578934842, volume: 0.004378518452327764,
  height: 0.9468253968253969}
- {id: 6, label: UNLABELED, length: 0.030699693557175015, volume: 0.005808238763291932,
  height: 0.9636243386243386}
- {id: 7, label: ARM_A, length: 0.06284559336259612, volume: 0.07640067911714772,
  height: 0.8496031746031745}
- {id: 8, label: LEG_B, length: 0.2190919904597118, volume: 0.24778840139397734, height: 0.2734126984126984}
- {id: 9, label: LEG_A, length: 0.20610743681382646, volume: 0.24662675364131895,
  height: 0.29563492063492064}
- {id: 10, label: ARM_B, length: 0.10322349190465321, volume: 0.029577338933071226,
  height: 0.9692460317460317}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 7]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 7]
- [4, 8]
- [4, 9]
- [5, 6]
- [5, 7]
- [5, 10]
- [6, 7]
- [6, 10]
- [7, 10]
- [8, 9]
