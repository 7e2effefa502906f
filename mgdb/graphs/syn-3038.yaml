id: syn-3038
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.023660536476371227, volume: 0.0013907187820231298,
  height: 0.832258064516129}
- {id: 1, label: ARM_B, length: 0.16648393541441714, volume: 0.10181525398916703,
  height: 0.8262672811059907}
- {id: 2, label: LEG_B, length: 0.21312236975851329, volume: 0.27053140096618356,
  height: 0.26219054763690913}
- {id: 3, label: BODY, length: 0.05267890559779524, volume: 0.13087395696091347, height: 0.6059907834101382}
- {id: 4, label: HEAD, length: 0.13583221145353977, volume: 0.13475333040550433, height: 0.9209157127991676}
- {id: 5, label: LEG_A, length: 0.22119253812994685, volume: 0.26130873956960915,
  height: 0.2554985337243401}
- {id: 6, label: ARM_A, length: 0.16336896669304515, volume: 0.09793588054457619,
  height: 0.8267281105990784}
- {id: 7, label: UNLABELED, length: 0.02366053647637121, volume: 0.0013907187820231298,
  height: 0.832258064516129}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
