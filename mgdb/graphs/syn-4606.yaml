id: syn-4606
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1905
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1905
nodes:
- {id: 0, label: ARM_A, length: 0.10749814946252294, volume: 0.07368886921885372,
  height: 0.7225262197902418}
- {id: 1, label: HEAD_UPARM, length: 0.1035098623488858, volume: 0.1647857195544737,
  height: 0.9007321274763136}
- {id: 2, label: BODY_LEGS, length: 0.1900444215907953, volume: 0.3865899535295419,
  height: 0.5827633378932969}
- {id: 3, label: UNLABELED, length: 0.014984001604487379, volume: 0.005532197388802832,
  height: 0.7803617571059431}
- {id: 4, label: LEG_A, length: 0.20965102191461144, volume: 0.12207715571291583,
  height: 0.18237454100367195}
- {id: 5, label: ARM_B, length: 0.16600859481059796, volume: 0.11809397359297778,
  height: 0.7021466905187835}
- {id: 6, label: LEG_B, length: 0.20830394826809925, volume: 0.12923213100243416,
  height: 0.18793211816467634}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [4, 6]
