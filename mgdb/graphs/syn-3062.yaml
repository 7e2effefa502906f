id: syn-3062
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17437864726240782, volume: 0.1009009009009009, height: 0.7634095634095636}
- {id: 1, label: LEG_B, length: 0.21138351419327775, volume: 0.2609009009009009, height: 0.24761904761904766}
- {id: 2, label: LOWBODY, length: 0.06992533445785619, volume: 0.07171171171171171,
  height: 0.5663461538461538}
- {id: 3, label: UNLABELED, length: 0.013036137671008682, volume: 0.008432432432432434,
  height: 0.5}
- {id: 4, label: BODY, length: 0.047551134958318274, volume: 0.08389189189189189,
  height: 0.6089743589743589}
- {id: 5, label: HEAD, length: 0.08417798387124092, volume: 0.12432432432432432, height: 0.8607287449392711}
- {id: 6, label: LEG_A, length: 0.21921038921963734, volume: 0.25282882882882884,
  height: 0.24114490161001784}
- {id: 7, label: ARM_A, length: 0.180336858366253, volume: 0.09700900900900901, height: 0.7638253638253638}
edges:
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
