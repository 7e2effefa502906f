id: syn-4070
topology: ARM+BODY+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2550
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2550
nodes:
- {id: 0, label: LOWARM_A, length: 0.1335164059270921, volume: 0.10090184289635341,
  height: 0.5931613431613432}
- {id: 1, label: LEG_A, length: 0.2272226916962794, volume: 0.16978172787870865, height: 0.2386314886314886}
- {id: 2, label: HEAD_UPARM, length: 0.08711390703826663, volume: 0.15671154097503592,
  height: 0.9048048048048049}
- {id: 3, label: LOWBODY, length: 0.024506488044415308, volume: 0.031891256044961444,
  height: 0.5461711711711711}
- {id: 4, label: BODY, length: 0.04164991490533471, volume: 0.06927199058946543, height: 0.6148648648648648}
- {id: 5, label: BODY_UPARM, length: 0.06405776914648785, volume: 0.13174748398902106,
  height: 0.73013923013923}
- {id: 6, label: ARM_A, length: 0.17135454740666428, volume: 0.10599921578878577,
  height: 0.6978645311978645}
- {id: 7, label: LEG_B, length: 0.2505782758354597, volume: 0.23369494183766829, height: 0.3034105534105534}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
