id: syn-4383
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1110
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1110
nodes:
- {id: 0, label: ARM_A, length: 0.16038795345366036, volume: 0.0985032621210183, height: 0.6242603550295859}
- {id: 1, label: HEAD, length: 0.07790102665713704, volume: 0.09875911474990405, height: 0.7904761904761906}
- {id: 2, label: BODY_LEGS, length: 0.17612699840395132, volume: 0.45899961622105667,
  height: 0.5113122171945701}
- {id: 3, label: ARM_B, length: 0.2018039645850303, volume: 0.10144556735320455, height: 0.8427197802197801}
- {id: 4, label: LEG_A, length: 0.1881367725479852, volume: 0.12319304080849432, height: 0.15093729799612154}
- {id: 5, label: LEG_B, length: 0.19564328435223596, volume: 0.11909939874632212,
  height: 0.1466248037676609}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
