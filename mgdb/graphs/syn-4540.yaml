id: syn-4540
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 555
nodes:
- {id: 0, label: ARM_B, length: 0.15597004783259022, volume: 0.09391106840220145,
  height: 0.8519047619047622}
- {id: 1, label: LEG_A, length: 0.1990228901663946, volume: 0.18852100987158205, height: 0.2650793650793651}
- {id: 2, label: BODY, length: 0.018776645148823688, volume: 0.018869572813837686,
  height: 0.7928571428571428}
- {id: 3, label: HEAD, length: 0.07360619381768706, volume: 0.12728225736000698, height: 0.9071428571428573}
- {id: 4, label: BODY_LEGS, length: 0.21489249697123125, volume: 0.1987420284790775,
  height: 0.2435714285714286}
- {id: 5, label: LOWBODY, length: 0.10460112418274713, volume: 0.26670743426225213,
  height: 0.6428571428571428}
- {id: 6, label: ARM_A, length: 0.19967021205265625, volume: 0.10509303747706823,
  height: 0.8314285714285714}
- {id: 7, label: UNLABELED, length: 0.01835011270315068, volume: 0.0005241548003843802,
  height: 0.9}
- {id: 8, label: UNLABELED, length: 0.015110277124719055, volume: 0.0003494365335895868,
  height: 0.8857142857142858}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
