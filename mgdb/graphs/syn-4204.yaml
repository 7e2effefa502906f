id: syn-4204
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 780
nodes:
- {id: 0, label: ARM_A, length: 0.1916929925864345, volume: 0.09659015523417806, height: 0.8688172043010752}
- {id: 1, label: BODY_LEGS, length: 0.12816531017135915, volume: 0.34284197956746715,
  height: 0.6251811594202897}
- {id: 2, label: BODY, length: 0.021882912945245834, volume: 0.02069789040732387,
  height: 0.7927083333333332}
- {id: 3, label: HEAD, length: 0.07707438356553738, volume: 0.10547963380655433, height: 0.8999999999999999}
- {id: 4, label: LEG_A, length: 0.2020447997656409, volume: 0.17049223829109725, height: 0.2745098039215686}
- {id: 5, label: ARM_B, length: 0.15211636764163997, volume: 0.07907655565875016,
  height: 0.8384259259259256}
- {id: 6, label: LEG_B, length: 0.22702323332414223, volume: 0.18482154703462916,
  height: 0.2436458333333333}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
