id: syn-4047
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1680
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1680
nodes:
- {id: 0, label: ARM_B, length: 0.18062812070596218, volume: 0.1180108544743153, height: 0.8197916666666666}
- {id: 1, label: LEG_B, length: 0.21110299226812798, volume: 0.17240944086835794,
  height: 0.22245065789473686}
- {id: 2, label: BODY_LEGS, length: 0.12184281758103184, volume: 0.3316925407042787,
  height: 0.515625}
- {id: 3, label: BODY, length: 0.025291784502426445, volume: 0.03306828221633219,
  height: 0.7208333333333332}
- {id: 4, label: HEAD, length: 0.08393348674777101, volume: 0.10703016534141108, height: 0.866815476190476}
- {id: 5, label: LEG_A, length: 0.2169195807393863, volume: 0.16458412217594345, height: 0.23478618421052627}
- {id: 6, label: ARM_A, length: 0.16028121745529442, volume: 0.07320459421936136,
  height: 0.8562885802469137}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
