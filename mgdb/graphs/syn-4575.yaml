id: syn-4575
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: '13_26:15'
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 15
nodes:
- {id: 0, label: ARM_B, length: 0.14822784130565647, volume: 0.09080088420336675,
  height: 0.809074074074074}
- {id: 1, label: HEAD, length: 0.07469459224519376, volume: 0.11579663322564186, height: 0.9193162393162392}
- {id: 2, label: BODY_LEGS, length: 0.18930473659605562, volume: 0.45468457745281404,
  height: 0.5733333333333334}
- {id: 3, label: BODY, length: 0.023231469485950278, volume: 0.013433089610610436,
  height: 0.8077777777777778}
- {id: 4, label: LEG_B, length: 0.1757677921835972, volume: 0.11112055772827747, height: 0.17425287356321836}
- {id: 5, label: ARM_A, length: 0.20497561665514713, volume: 0.11851725896956297,
  height: 0.7944086021505375}
- {id: 6, label: LEG_A, length: 0.18379795152839948, volume: 0.09564699880972621,
  height: 0.16933333333333334}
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
