id: syn-3814
topology: BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1950
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1950
nodes:
- {id: 0, label: LOWARM_A, length: 0.07873945028240377, volume: 0.06872980362913249,
  height: 0.5688888888888889}
- {id: 1, label: LEG_A, length: 0.2840018527976798, volume: 0.18953517275664927, height: 0.2500483091787439}
- {id: 2, label: LOWBODY, length: 0.02272746694658771, volume: 0.01913994531444196,
  height: 0.5722222222222222}
- {id: 3, label: BODY, length: 0.03541439004619628, volume: 0.04486701466567238, height: 0.6199999999999999}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.18584195198474388, volume: 0.3826746209296545,
  height: 0.8266666666666667}
- {id: 5, label: LEG_B, length: 0.28089059080808265, volume: 0.22271936365896097,
  height: 0.2875362318840579}
- {id: 6, label: LOWARM_B, length: 0.11238429713430594, volume: 0.07233407904548844,
  height: 0.592156862745098}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
