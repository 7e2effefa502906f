id: syn-3843
topology: ARM+BODY+BODY_ARM+HEAD_UPARMS_BODY+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_A, length: 0.1846754669970657, volume: 0.1012817290776577, height: 0.6914414414414415}
- {id: 1, label: BODY_ARM, length: 0.08585315357939108, volume: 0.2049509927117366,
  height: 0.7033033033033034}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.10135469943253796, volume: 0.19841668760995226,
  height: 0.9051051051051051}
- {id: 3, label: LEG_A, length: 0.2874133872019413, volume: 0.24729831615983913, height: 0.2919481981981982}
- {id: 4, label: BODY, length: 0.03733850083128158, volume: 0.0545363156572003, height: 0.5735735735735736}
- {id: 5, label: LEG_B, length: 0.2394502480710302, volume: 0.14953505906006534, height: 0.29755469755469754}
- {id: 6, label: LOWARM_A, length: 0.06391454388675227, volume: 0.04398089972354863,
  height: 0.5319819819819819}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
