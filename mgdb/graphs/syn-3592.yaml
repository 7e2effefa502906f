id: syn-3592
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_l+walk_r+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_l
  left_arm_pose: walk_r
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.021546420337548024, volume: 0.0013698630136986301,
  height: 0.7111111111111111}
- {id: 1, label: UNLABELED, length: 0.01606645256627674, volume: 0.0008338296605122096,
  height: 0.7191358024691358}
- {id: 2, label: ARM_B, length: 0.19370271176924764, volume: 0.11346039309112567,
  height: 0.7917478882391165}
- {id: 3, label: LEG_B, length: 0.22127705564425337, volume: 0.2465753424657534, height: 0.27840400787260694}
- {id: 4, label: BODY, length: 0.0775788171342767, volume: 0.16855270994639668, height: 0.654563059791818}
- {id: 5, label: HEAD, length: 0.09513135515426892, volume: 0.1396664681357951, height: 0.8882391163092918}
- {id: 6, label: LEG_A, length: 0.23316682418888932, volume: 0.22638475282906492,
  height: 0.2445267489711934}
- {id: 7, label: ARM_A, length: 0.14153036320523946, volume: 0.10315664085765336,
  height: 0.6695156695156695}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
