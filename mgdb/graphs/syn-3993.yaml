id: syn-3993
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_A, length: 0.16264511297014358, volume: 0.09440606799404036,
  height: 0.7219613980177361}
- {id: 1, label: HEAD, length: 0.07946106431769583, volume: 0.11986997155627793, height: 0.9084507042253522}
- {id: 2, label: UNLABELED, length: 0.015567809964090799, volume: 0.007855885141541378,
  height: 0.8028169014084506}
- {id: 3, label: ARM_B, length: 0.18720100220769517, volume: 0.09982391981579304,
  height: 0.8341662880508859}
- {id: 4, label: BODY, length: 0.0933763022173239, volume: 0.21251523770824868, height: 0.676056338028169}
- {id: 5, label: LEG_A, length: 0.24068108007541225, volume: 0.23391575240417173,
  height: 0.2688575899843505}
- {id: 6, label: LEG_B, length: 0.22106762824763845, volume: 0.23161316537992685,
  height: 0.28978873239436614}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
