id: syn-4292
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 120
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.08869061309288363, volume: 0.15852081717093358,
  height: 0.9282051282051282}
- {id: 1, label: ARM_A, length: 0.19820496861238993, volume: 0.10718903542798035,
  height: 0.6807692307692308}
- {id: 2, label: BODY_ARM, length: 0.10833605751425315, volume: 0.24347039048357902,
  height: 0.7384615384615384}
- {id: 3, label: LEG_A, length: 0.2992872484411026, volume: 0.24825446082234293, height: 0.30174825174825165}
- {id: 4, label: LEG_B, length: 0.30548111233937075, volume: 0.24256529609516422,
  height: 0.31608391608391595}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
