id: syn-4083
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_A, length: 0.17491127562505923, volume: 0.11900805317653074,
  height: 0.7176511954992968}
- {id: 1, label: LEG_A, length: 0.30129115993244127, volume: 0.14048319059184455,
  height: 0.17215189873417722}
- {id: 2, label: BODY_LEGS, length: 0.17640096124157587, volume: 0.42362265115684516,
  height: 0.5952492576965149}
- {id: 3, label: LEG_A, length: 0.20215634251693085, volume: 0.1186245685798287, height: 0.24050632911392406}
- {id: 4, label: HEAD_UPARM, length: 0.11415076529446676, volume: 0.18739613958839318,
  height: 0.8858538751943149}
- {id: 5, label: LEG_B, length: 0.031089495389526153, volume: 0.010865396906557587,
  height: 0.03797468354430379}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 5]
