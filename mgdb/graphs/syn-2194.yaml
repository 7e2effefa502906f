id: syn-2194
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1777961342463733, volume: 0.11074418247446433, height: 0.740495137046861}
- {id: 1, label: LEG_B, length: 0.25532023648515495, volume: 0.2546655402810844, height: 0.2764423076923077}
- {id: 2, label: BODY, length: 0.0745316559914074, volume: 0.15590200445434302, height: 0.6675213675213676}
- {id: 3, label: HEAD, length: 0.0941484862049639, volume: 0.13140311804008908, height: 0.8903133903133903}
- {id: 4, label: LEG_A, length: 0.22040735282572707, volume: 0.23569618308885648,
  height: 0.4682692307692307}
- {id: 5, label: ARM_A, length: 0.17779613424637336, volume: 0.11158897166116274,
  height: 0.740495137046861}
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
