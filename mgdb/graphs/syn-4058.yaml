id: syn-4058
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2190
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2190
nodes:
- {id: 0, label: ARM_B, length: 0.15861033183288162, volume: 0.10606664011681935,
  height: 0.8232323232323232}
- {id: 1, label: LEG_B, length: 0.2644175002003249, volume: 0.24386034780300017, height: 0.2869391590321822}
- {id: 2, label: BODY, length: 0.07359330905769719, volume: 0.17775122793043943, height: 0.6072261072261071}
- {id: 3, label: HEAD, length: 0.09134587563641938, volume: 0.12836851188105672, height: 0.862448009506833}
- {id: 4, label: LEG_A, length: 0.2528780765633136, volume: 0.2652329749103943, height: 0.2855297157622739}
- {id: 5, label: ARM_A, length: 0.15915490670936325, volume: 0.07872029735829021,
  height: 0.8447940947940948}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
