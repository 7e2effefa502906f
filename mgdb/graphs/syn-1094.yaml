id: syn-1094
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat+arms_raised+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
  left_arm_pose: arms_raised
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.15066109907555153, volume: 0.1282471523395886, height: 0.4736519607843137}
- {id: 1, label: LEG_B, length: 0.14550756801561857, volume: 0.08366795050397444,
  height: 0.13666666666666666}
- {id: 2, label: LEG_A, length: 0.07779172601159538, volume: 0.17389166598377448,
  height: 0.352124183006536}
- {id: 3, label: LOWBODY, length: 0.043447600434711596, volume: 0.08776530361386543,
  height: 0.478921568627451}
- {id: 4, label: HEAD_UPARMS_BODY, length: 0.17145743009231512, volume: 0.18306973694993034,
  height: 0.7064075630252101}
- {id: 5, label: LEG_A, length: 0.22243590004554398, volume: 0.2531344751290666, height: 0.20588235294117652}
- {id: 6, label: BODY, length: 0.029735421570682676, volume: 0.02712447758747849,
  height: 0.5833333333333333}
- {id: 7, label: ARM_A, length: 0.15896325475398118, volume: 0.06309923789232157,
  height: 0.8156108597285067}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [6, 7]
