id: syn-4208
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_A, length: 0.17812443463320965, volume: 0.10198102678571429,
  height: 0.6143250688705234}
- {id: 1, label: LOWBODY, length: 0.012831694178895615, volume: 0.012137276785714286,
  height: 0.8181818181818181}
- {id: 2, label: HEAD, length: 0.08928854389601572, volume: 0.13253348214285715, height: 0.7627840909090909}
- {id: 3, label: BODY, length: 0.05615322666667302, volume: 0.13406808035714288, height: 0.8653198653198654}
- {id: 4, label: ARM_B, length: 0.185886124471847, volume: 0.08258928571428571, height: 0.496103896103896}
- {id: 5, label: BODY_LEGS, length: 0.26010394184940977, volume: 0.35253906250000006,
  height: 0.8386187455954898}
- {id: 6, label: LEG_A, length: 0.21761203430394918, volume: 0.18415178571428573,
  height: 0.43220668220668224}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
