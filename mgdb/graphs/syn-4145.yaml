id: syn-4145
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_B, length: 0.2174747799448127, volume: 0.1054018445322793, height: 0.794753086419753}
- {id: 1, label: BODY_LEGS, length: 0.13479248623660287, volume: 0.3595520421607378,
  height: 0.6111111111111112}
- {id: 2, label: BODY, length: 0.018849978797420293, volume: 0.011067193675889327,
  height: 0.798611111111111}
- {id: 3, label: HEAD, length: 0.06696049221670985, volume: 0.11014492753623187, height: 0.9097222222222221}
- {id: 4, label: LEG_B, length: 0.1910266695765464, volume: 0.15704874835309615, height: 0.2040895061728395}
- {id: 5, label: LEG_A, length: 0.19156407437979175, volume: 0.15994729907773383,
  height: 0.23400673400673397}
- {id: 6, label: ARM_A, length: 0.17933151884811607, volume: 0.0968379446640316, height: 0.9075520833333333}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
