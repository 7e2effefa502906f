id: syn-4166
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:1020
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 1020
nodes:
- {id: 0, label: UNLABELED, length: 0.024150979186204912, volume: 0.0006565988181221274,
  height: 0.5786384976525821}
- {id: 1, label: ARM_A, length: 0.17832798741448316, volume: 0.09415627051871306,
  height: 0.7273517649104504}
- {id: 2, label: LEG_A, length: 0.23293043358992666, volume: 0.25489166119500983,
  height: 0.3522362243637262}
- {id: 3, label: LOWBODY, length: 0.07664012506370485, volume: 0.19829284307288247,
  height: 0.6760563380281692}
- {id: 4, label: BODY, length: 0.017740366817868607, volume: 0.015101772816808929,
  height: 0.8028169014084506}
- {id: 5, label: HEAD, length: 0.07873870201150922, volume: 0.10860144451739988, height: 0.9261345852895149}
- {id: 6, label: LEG_B, length: 0.2274728215569609, volume: 0.24464871963230467, height: 0.26869745605415435}
- {id: 7, label: ARM_B, length: 0.16399858435934153, volume: 0.08365068942875903,
  height: 0.7038642109064646}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
