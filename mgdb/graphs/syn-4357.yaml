id: syn-4357
topology: ARM+BODY_LEGS+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_A, length: 0.1881838112774983, volume: 0.07927209273339149, height: 0.7421150278293136}
- {id: 1, label: LEG_B, length: 0.20631058748918157, volume: 0.13174622958992893,
  height: 0.2015533486121721}
- {id: 2, label: BODY_UPARM, length: 0.08452971582372652, volume: 0.18085504175495448,
  height: 0.7792207792207791}
- {id: 3, label: HEAD_UPARM, length: 0.07962111403082933, volume: 0.11803564751339896,
  height: 0.9285714285714285}
- {id: 4, label: BODY_LEGS, length: 0.1421728076650172, volume: 0.307490963479995,
  height: 0.5582533408620365}
- {id: 5, label: LEG_A, length: 0.20257364249127457, volume: 0.11354854792471643,
  height: 0.18971224853577795}
- {id: 6, label: LOWARM_A, length: 0.09660832122247241, volume: 0.06905147700361461,
  height: 0.6452922077922078}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
