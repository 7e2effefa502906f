id: syn-4169
topology: ARM_C+HEAD_BODY_ARMS+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:1110
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 1110
nodes:
- {id: 0, label: ARM_C, length: 0.1659871156948235, volume: 0.14324258032867304, height: 0.5606975184439973}
- {id: 1, label: LEG_A, length: 0.30240266227728135, volume: 0.22798626441010547,
  height: 0.2746478873239437}
- {id: 2, label: LOWARM_A, length: 0.04037504464097667, volume: 0.05273485405935737,
  height: 0.6126760563380281}
- {id: 3, label: UNLABELED, length: 0.013545291237314136, volume: 0.0062545989698307575,
  height: 0.5633802816901409}
- {id: 4, label: LEG_B, length: 0.2900808343202495, volume: 0.2305616875153299, height: 0.2619047619047619}
- {id: 5, label: HEAD_BODY_ARMS, length: 0.18760905182935483, volume: 0.3392200147167035,
  height: 0.823943661971831}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
