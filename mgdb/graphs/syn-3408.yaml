id: syn-3408
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.14288497995662658, volume: 0.07757685352622062,
  height: 0.8353535353535352}
- {id: 1, label: BODY, length: 0.04852945760503669, volume: 0.028752260397830024,
  height: 0.7264309764309763}
- {id: 2, label: LOWBODY, length: 0.015512216744748222, volume: 0.012718505123568416,
  height: 0.6603535353535354}
- {id: 3, label: LEG_B, length: 0.2272362251130224, volume: 0.24611211573236894, height: 0.21868686868686868}
- {id: 4, label: LOWBODY, length: 0.07491487031421132, volume: 0.1817359855334539,
  height: 0.5404040404040403}
- {id: 5, label: HEAD, length: 0.0659634625358652, volume: 0.10012055455093431, height: 0.7333333333333334}
- {id: 6, label: LOWBODY, length: 0.0485294576050367, volume: 0.026220614828209768,
  height: 0.7264309764309763}
- {id: 7, label: LEG_A, length: 0.21803213342407793, volume: 0.23779385171790238,
  height: 0.23555871212121213}
- {id: 8, label: LOWBODY, length: 0.015512216744748222, volume: 0.012718505123568416,
  height: 0.6603535353535354}
- {id: 9, label: ARM_A, length: 0.14288497995662658, volume: 0.07625075346594336,
  height: 0.8353535353535352}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 5]
- [2, 8]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 8]
- [6, 9]
- [8, 9]
