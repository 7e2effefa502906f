id: syn-4355
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 540
nodes:
- {id: 0, label: ARM_A, length: 0.15038084003945001, volume: 0.08273332427659284,
  height: 0.8416098669263226}
- {id: 1, label: BODY, length: 0.08055164686322773, volume: 0.20608612960195627, height: 0.6260548523206751}
- {id: 2, label: UNLABELED, length: 0.015534919885211822, volume: 0.008694470859937508,
  height: 0.7369901547116737}
- {id: 3, label: HEAD, length: 0.07818841024108625, volume: 0.12240184757505773, height: 0.8541666666666666}
- {id: 4, label: ARM_B, length: 0.1685843011226418, volume: 0.09808449938867002, height: 0.8489742470536884}
- {id: 5, label: LEG_A, length: 0.2415534198941652, volume: 0.22727890232305392, height: 0.2541458149347463}
- {id: 6, label: LEG_B, length: 0.2652064619542172, volume: 0.2547208259747317, height: 0.2545423232584173}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [5, 6]
