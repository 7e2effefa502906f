id: syn-3951
topology: ARM+BODY+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3420
nodes:
- {id: 0, label: LOWARM_A, length: 0.10572475309891763, volume: 0.08993902439024391,
  height: 0.5419799498746866}
- {id: 1, label: LEG_B, length: 0.2203394942544557, volume: 0.1284298780487805, height: 0.20218228498074453}
- {id: 2, label: LEG_A, length: 0.057515765898071176, volume: 0.08015752032520326,
  height: 0.5131578947368421}
- {id: 3, label: BODY, length: 0.023672011557755265, volume: 0.027311991869918704,
  height: 0.5745614035087719}
- {id: 4, label: BODY_UPARM, length: 0.08700538875506413, volume: 0.201219512195122,
  height: 0.6907894736842105}
- {id: 5, label: HEAD_UPARM, length: 0.09300101223659539, volume: 0.14341971544715448,
  height: 0.8942208462332301}
- {id: 6, label: LEG_A, length: 0.2573630113955595, volume: 0.23094512195121955, height: 0.30359435173299104}
- {id: 7, label: ARM_A, length: 0.15537856280358112, volume: 0.09857723577235773,
  height: 0.6959064327485379}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
