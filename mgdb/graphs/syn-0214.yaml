id: syn-0214
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.21744336385351948, volume: 0.1880104792726152, height: 0.2572916666666667}
- {id: 1, label: ARM_B, length: 0.18532561795568422, volume: 0.1396208969024503, height: 0.7170138888888887}
- {id: 2, label: LOWBODY, length: 0.01032396908670619, volume: 0.01124980736631222,
  height: 0.5324074074074074}
- {id: 3, label: BODY, length: 0.09032013523020259, volume: 0.20110957004160887, height: 0.6604938271604938}
- {id: 4, label: LOWBODY, length: 0.014600297099940457, volume: 0.021420866081060256,
  height: 0.5381944444444444}
- {id: 5, label: HEAD, length: 0.0713810249579522, volume: 0.10309754969949145, height: 0.901851851851852}
- {id: 6, label: ARM_A, length: 0.18918980922396078, volume: 0.14254892895669596,
  height: 0.7129629629629629}
- {id: 7, label: LEG_A, length: 0.2214157825920341, volume: 0.19294190167976577, height: 0.2399870801033591}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
