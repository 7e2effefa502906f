id: syn-4128
topology: ARM_C+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_C, length: 0.28149921797813604, volume: 0.2211167765203333, height: 0.6825071225071224}
- {id: 1, label: HEAD, length: 0.09520827456566154, volume: 0.14289267504041786, height: 0.9060740740740739}
- {id: 2, label: BODY, length: 0.017313407229437323, volume: 0.01094391244870041,
  height: 0.7881481481481482}
- {id: 3, label: BODY_LEGS, length: 0.1445729223361117, volume: 0.31326949384404923,
  height: 0.62}
- {id: 4, label: LEG_A, length: 0.24696626191813242, volume: 0.1489864444720806, height: 0.21606837606837603}
- {id: 5, label: LEG_B, length: 0.21443991597252102, volume: 0.16279069767441862,
  height: 0.2533333333333333}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
