id: syn-4546
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 375
nodes:
- {id: 0, label: UNLABELED, length: 0.01823489472383003, volume: 0.0008510638297872341,
  height: 0.5642857142857143}
- {id: 1, label: UNLABELED, length: 0.021847999089377665, volume: 0.0014468085106382979,
  height: 0.5714285714285714}
- {id: 2, label: ARM_A, length: 0.15678956341302472, volume: 0.11080851063829787,
  height: 0.723152709359606}
- {id: 3, label: BODY, length: 0.06049479255776241, volume: 0.03617021276595745, height: 0.8207792207792207}
- {id: 4, label: HEAD, length: 0.06670947956252454, volume: 0.12238297872340426, height: 0.9142857142857144}
- {id: 5, label: LOWBODY, length: 0.01862966306074535, volume: 0.011659574468085106,
  height: 0.7964285714285713}
- {id: 6, label: ARM_B, length: 0.16998053229470295, volume: 0.08085106382978723,
  height: 0.8722943722943723}
- {id: 7, label: LOWBODY, length: 0.07136597377896044, volume: 0.14629787234042554,
  height: 0.6872448979591836}
- {id: 8, label: LOWBODY, length: 0.05224557609517891, volume: 0.051574468085106386,
  height: 0.6837662337662338}
- {id: 9, label: LEG_B, length: 0.1719094251055427, volume: 0.2145531914893617, height: 0.6534632034632033}
- {id: 10, label: LEG_A, length: 0.19179210031835034, volume: 0.22340425531914895,
  height: 0.30016611295681067}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [7, 10]
- [8, 9]
- [8, 10]
- [9, 10]
