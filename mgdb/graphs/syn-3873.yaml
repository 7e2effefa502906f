id: syn-3873
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1050
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1050
nodes:
- {id: 0, label: LEG_B, length: 0.23638308898241653, volume: 0.21064330543933052,
  height: 0.31328073635765935}
- {id: 1, label: BODY, length: 0.09075504862978058, volume: 0.27052824267782427, height: 0.7991452991452992}
- {id: 2, label: LEG_A, length: 0.23134650027406853, volume: 0.20920502092050208,
  height: 0.29752970606629137}
- {id: 3, label: ARM_B, length: 0.16482547016927615, volume: 0.09754184100418409,
  height: 0.765532544378698}
- {id: 4, label: UNLABELED, length: 0.01582191493112307, volume: 0.009414225941422594,
  height: 0.8867521367521368}
- {id: 5, label: ARM_A, length: 0.176536498222034, volume: 0.08642782426778242, height: 0.7630579297245963}
- {id: 6, label: HEAD, length: 0.08433147879130112, volume: 0.11623953974895396, height: 0.9442800788954635}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
