id: syn-3064
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.016959167159022726, volume: 0.00069713400464756,
  height: 0.8397435897435898}
- {id: 1, label: UNLABELED, length: 0.018839103851587734, volume: 0.0024786986831913244,
  height: 0.8512820512820515}
- {id: 2, label: ARM_B, length: 0.1442077638514417, volume: 0.09604957397366382, height: 0.8547008547008548}
- {id: 3, label: UNLABELED, length: 0.018746518882080034, volume: 0.00069713400464756,
  height: 0.8538461538461537}
- {id: 4, label: UNLABELED, length: 0.01965250736129668, volume: 0.0010844306738962044,
  height: 0.8538461538461537}
- {id: 5, label: LEG_B, length: 0.20139882774226206, volume: 0.24415182029434546,
  height: 0.2824149845426441}
- {id: 6, label: BODY, length: 0.06293135542568437, volume: 0.18156467854376454, height: 0.6797720797720797}
- {id: 7, label: HEAD, length: 0.09280147580787496, volume: 0.1236250968241673, height: 0.9131701631701632}
- {id: 8, label: LEG_A, length: 0.210824530601549, volume: 0.24848954298993026, height: 0.27777777777777773}
- {id: 9, label: ARM_A, length: 0.15214881818846665, volume: 0.09829589465530596,
  height: 0.8549450549450547}
- {id: 10, label: UNLABELED, length: 0.013638275905059026, volume: 0.0006196746707978311,
  height: 0.8525641025641024}
- {id: 11, label: UNLABELED, length: 0.013395728705154852, volume: 0.00030983733539891554,
  height: 0.8541666666666665}
- {id: 12, label: UNLABELED, length: 0.010106436299217435, volume: 0.0005422153369481022,
  height: 0.8568376068376067}
- {id: 13, label: UNLABELED, length: 0.024349490219302643, volume: 0.00139426800929512,
  height: 0.8435897435897435}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 6]
- [2, 7]
- [2, 9]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 9]
- [9, 10]
- [9, 12]
- [10, 12]
- [11, 12]
- [11, 13]
- [12, 13]
