id: syn-3043
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.22551376099416293, volume: 0.2720906728270286, height: 0.2017279485633916}
- {id: 1, label: ARM_B, length: 0.18608861772823937, volume: 0.104317066127635, height: 0.5356167783569123}
- {id: 2, label: BODY, length: 0.05953747925084348, volume: 0.15174704013860812, height: 0.48734177215189867}
- {id: 3, label: LEG_A, length: 0.2403483896092891, volume: 0.26090095293098464, height: 0.20032604526275402}
- {id: 4, label: UNLABELED, length: 0.013390654202764429, volume: 0.007724516315333525,
  height: 0.5935302390998592}
- {id: 5, label: HEAD, length: 0.08669306942938705, volume: 0.11377418423332371, height: 0.7151898734177214}
- {id: 6, label: ARM_A, length: 0.1884280287853137, volume: 0.08944556742708634, height: 0.8034458509142053}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
