id: syn-1304
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: pose
  name: hands_clasped
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
nodes:
- {id: 0, label: ARM_C, length: 0.3054839998751165, volume: 0.20231809401159045, height: 0.8025974025974025}
- {id: 1, label: LEG_B, length: 0.23504352439984744, volume: 0.22858982614294912,
  height: 0.2631857937980387}
- {id: 2, label: LOWBODY, length: 0.0479489089625865, volume: 0.03451384417256922,
  height: 0.7001180637544275}
- {id: 3, label: BODY, length: 0.02808782056929034, volume: 0.021764327108821632,
  height: 0.8645640074211504}
- {id: 4, label: LOWBODY, length: 0.04794890896258653, volume: 0.13019961365099805,
  height: 0.6363636363636364}
- {id: 5, label: LOWBODY, length: 0.03667678111769986, volume: 0.05782356728911783,
  height: 0.7483766233766233}
- {id: 6, label: UNLABELED, length: 0.01851950474505766, volume: 0.00798454603992273,
  height: 0.8344155844155844}
- {id: 7, label: HEAD, length: 0.04865465100927569, volume: 0.09671603348358017, height: 0.9285714285714285}
- {id: 8, label: LEG_A, length: 0.2316359003585396, volume: 0.22009014810045072, height: 0.2631857937980387}
edges:
- [0, 5]
- [0, 6]
- [1, 4]
- [1, 8]
- [2, 4]
- [2, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 8]
- [5, 6]
- [6, 7]
