id: syn-3980
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4170
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4170
nodes:
- {id: 0, label: LEG_B, length: 0.1746161044772795, volume: 0.10584329349269589, height: 0.14058144165671047}
- {id: 1, label: BODY_LEGS, length: 0.20161635356120028, volume: 0.48831341301460823,
  height: 0.5370370370370369}
- {id: 2, label: LEG_A, length: 0.1746161044772795, volume: 0.09256308100929615, height: 0.13978494623655907}
- {id: 3, label: ARM_A, length: 0.17069443374427712, volume: 0.09150066401062418,
  height: 0.8703703703703703}
- {id: 4, label: ARM_B, length: 0.17002148449492546, volume: 0.09667994687915007,
  height: 0.8756287151348877}
- {id: 5, label: BODY, length: 0.014820162019521249, volume: 0.01301460823373174,
  height: 0.7654320987654322}
- {id: 6, label: HEAD, length: 0.0936153572255171, volume: 0.11208499335989376, height: 0.8703703703703703}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
