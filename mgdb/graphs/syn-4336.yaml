id: syn-4336
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 840
nodes:
- {id: 0, label: LEG_A, length: 0.033136949926970326, volume: 0.01957868649318463,
  height: 0.023684210526315787}
- {id: 1, label: LEG_B, length: 0.05200775422125075, volume: 0.021065675340768277,
  height: 0.009868421052631584}
- {id: 2, label: UNLABELED, length: 0.03093314167972556, volume: 0.00916976456009913,
  height: 0.060307017543859656}
- {id: 3, label: BODY_LEGS, length: 0.4206683205012468, volume: 0.6472118959107807,
  height: 0.44732854864433813}
- {id: 4, label: ARM_A, length: 0.14548283569729348, volume: 0.08252788104089219,
  height: 0.7035818713450294}
- {id: 5, label: HEAD, length: 0.10843635454685392, volume: 0.11672862453531596, height: 0.9074561403508772}
- {id: 6, label: UNLABELED, length: 0.028120292215634043, volume: 0.0033457249070631967,
  height: 0.0800438596491228}
- {id: 7, label: ARM_B, length: 0.18121435121102505, volume: 0.1003717472118959, height: 0.7969497607655502}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 7]
