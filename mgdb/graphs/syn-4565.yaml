id: syn-4565
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 375
nodes:
- {id: 0, label: ARM_B, length: 0.18031089542923925, volume: 0.14373680506685432,
  height: 0.6532451923076922}
- {id: 1, label: BODY_LEGS, length: 0.12266750994046707, volume: 0.2592364532019705,
  height: 0.6249999999999999}
- {id: 2, label: HEAD_UPARM, length: 0.10557547780568484, volume: 0.18455313159746659,
  height: 0.8984374999999999}
- {id: 3, label: UNLABELED, length: 0.0167106992010544, volume: 0.005541871921182266,
  height: 0.78125}
- {id: 4, label: LEG_B, length: 0.22575995567662108, volume: 0.1702146375791696, height: 0.246875}
- {id: 5, label: LEG_A, length: 0.21995484845756405, volume: 0.163881069669247, height: 0.2421875}
- {id: 6, label: ARM_A, length: 0.12902061348936933, volume: 0.07283603096410979,
  height: 0.7057291666666666}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
