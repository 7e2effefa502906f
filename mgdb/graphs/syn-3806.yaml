id: syn-3806
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1680
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1680
nodes:
- {id: 0, label: ARM_A, length: 0.17446206204158976, volume: 0.10335051546391752,
  height: 0.7207977207977208}
- {id: 1, label: LEG_A, length: 0.20732310925465294, volume: 0.11920103092783504,
  height: 0.17699430199430194}
- {id: 2, label: BODY_LEGS, length: 0.18150762248827, volume: 0.4216494845360825,
  height: 0.5837606837606837}
- {id: 3, label: HEAD, length: 0.09334095257554963, volume: 0.13402061855670103, height: 0.8966817496229261}
- {id: 4, label: LEG_B, length: 0.19921384366700473, volume: 0.11778350515463917,
  height: 0.17735042735042736}
- {id: 5, label: ARM_B, length: 0.14415240997293277, volume: 0.10399484536082473,
  height: 0.7222222222222218}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
