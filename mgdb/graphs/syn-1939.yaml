id: syn-1939
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_r+arm_raised_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_r
  left_arm_pose: arm_raised_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1830373617964154, volume: 0.09793169793169794, height: 0.7135549872122762}
- {id: 1, label: LEG_B, length: 0.25178653673411083, volume: 0.24492544492544494,
  height: 0.20960530373111314}
- {id: 2, label: BODY, length: 0.07699544860369295, volume: 0.19846079846079845, height: 0.5436913895993181}
- {id: 3, label: HEAD, length: 0.07401853597896133, volume: 0.11948051948051949, height: 0.733016304347826}
- {id: 4, label: ARM_A, length: 0.18363612562697865, volume: 0.10158730158730159,
  height: 0.8046772068511199}
- {id: 5, label: LEG_A, length: 0.20476620701630677, volume: 0.2361712361712362, height: 0.23922333704942392}
- {id: 6, label: UNLABELED, length: 0.025759784243534183, volume: 0.001443001443001443,
  height: 0.9869565217391305}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 6]
