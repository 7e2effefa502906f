id: syn-4373
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 810
nodes:
- {id: 0, label: UNLABELED, length: 0.025444614205923775, volume: 0.0010559662090813093,
  height: 0.7802197802197801}
- {id: 1, label: ARM_A, length: 0.17495043344827677, volume: 0.10784054910242871,
  height: 0.7274725274725276}
- {id: 2, label: ARM_B, length: 0.16648194078762707, volume: 0.09582893347412881,
  height: 0.837912087912088}
- {id: 3, label: UNLABELED, length: 0.02380217854253867, volume: 0.000791974656810982,
  height: 0.988095238095238}
- {id: 4, label: LEG_A, length: 0.21567698294208734, volume: 0.18651003167898625,
  height: 0.20010222335803723}
- {id: 5, label: LEG_B, length: 0.20304031880105244, volume: 0.17304646251319958,
  height: 0.21428571428571425}
- {id: 6, label: LOWBODY, length: 0.10364430897683737, volume: 0.3109820485744456,
  height: 0.5494505494505493}
- {id: 7, label: BODY, length: 0.014349153450042111, volume: 0.013991552270327348,
  height: 0.6837606837606838}
- {id: 8, label: HEAD, length: 0.07261006884561447, volume: 0.10995248152059134, height: 0.785485347985348}
edges:
- [0, 1]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 7]
- [2, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
- [7, 8]
