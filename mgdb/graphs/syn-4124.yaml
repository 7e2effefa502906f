id: syn-4124
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:1050
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 1050
nodes:
- {id: 0, label: ARM_B, length: 0.17157963677811944, volume: 0.11558473736372643,
  height: 0.6826839826839828}
- {id: 1, label: HEAD, length: 0.09048185232217222, volume: 0.12177898909811692, height: 0.8961038961038961}
- {id: 2, label: BODY, length: 0.016429421820894373, volume: 0.015113974231912783,
  height: 0.7889610389610389}
- {id: 3, label: BODY_LEGS, length: 0.1500980841023529, volume: 0.350222993062438,
  height: 0.6103896103896105}
- {id: 4, label: LEG_B, length: 0.22485434844039687, volume: 0.1485381565906838, height: 0.19946719946719946}
- {id: 5, label: ARM_A, length: 0.1241628082112283, volume: 0.10530227948463824, height: 0.6869446343130553}
- {id: 6, label: LEG_A, length: 0.22239384832483597, volume: 0.14345887016848363,
  height: 0.24789915966386555}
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
