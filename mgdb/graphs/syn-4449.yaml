id: syn-4449
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_B, length: 0.15402976728294185, volume: 0.11214133567222155,
  height: 0.7216435185185186}
- {id: 1, label: BODY, length: 0.08176086960589847, volume: 0.1369502568600426, height: 0.7226430976430978}
- {id: 2, label: LEG_B, length: 0.1576537964413363, volume: 0.0682871820573863, height: 0.13839285714285712}
- {id: 3, label: BODY_LEGS, length: 0.14955567836715752, volume: 0.3364240070166646,
  height: 0.4793595679012346}
- {id: 4, label: HEAD, length: 0.08945151072551859, volume: 0.11990978574113521, height: 0.9087301587301588}
- {id: 5, label: LEG_A, length: 0.15765379644133634, volume: 0.07204610951008647,
  height: 0.1393849206349206}
- {id: 6, label: ARM_A, length: 0.07550697059482446, volume: 0.09134193710061397,
  height: 0.7807239057239058}
- {id: 7, label: LOWBODY, length: 0.052967836310160846, volume: 0.04961784237564216,
  height: 0.673941798941799}
- {id: 8, label: LOWARM_A, length: 0.08141977423082554, volume: 0.013281543666207244,
  height: 0.6253561253561254}
edges:
- [0, 1]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 4]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 5]
- [3, 5]
- [3, 7]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
