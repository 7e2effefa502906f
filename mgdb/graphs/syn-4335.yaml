id: syn-4335
topology: ARM+BODY+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:1080
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 1080
nodes:
- {id: 0, label: UNLABELED, length: 0.029125049604430176, volume: 0.0017773263932969407,
  height: 0.5802816901408451}
- {id: 1, label: ARM_A, length: 0.1525032658150161, volume: 0.09394439507426686, height: 0.7222535211267607}
- {id: 2, label: LEG_A, length: 0.24561763093944336, volume: 0.22990986416148282,
  height: 0.276248399487836}
- {id: 3, label: BODY_UPARM, length: 0.08646725482066563, volume: 0.18598451187000128,
  height: 0.7042253521126761}
- {id: 4, label: HEAD_UPARM, length: 0.08927660561089075, volume: 0.16059413482290216,
  height: 0.9014084507042256}
- {id: 5, label: LEG_B, length: 0.06839928277015801, volume: 0.11514535990859466,
  height: 0.5070422535211269}
- {id: 6, label: BODY, length: 0.014562524802215092, volume: 0.015107274343023995,
  height: 0.5915492957746479}
- {id: 7, label: LOWARM_A, length: 0.13332796421035945, volume: 0.10257712327028058,
  height: 0.5570422535211267}
- {id: 8, label: LEG_A, length: 0.1807204214268215, volume: 0.09496001015615083, height: 0.22626079054975012}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [3, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
- [7, 8]
