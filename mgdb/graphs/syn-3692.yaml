id: syn-3692
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.033763898010291886, volume: 0.002547616159165352,
  height: 0.9071134626690184}
- {id: 1, label: ARM_A, length: 0.17700002694606698, volume: 0.11094261797889117,
  height: 0.85663082437276}
- {id: 2, label: UNLABELED, length: 0.02254383414783485, volume: 0.001031177969185976,
  height: 0.9053497942386831}
- {id: 3, label: LEG_B, length: 0.2602458704414821, volume: 0.24329734320029114, height: 0.2503832808843701}
- {id: 4, label: LOWARM_A, length: 0.03222979767314946, volume: 0.04434065267499696,
  height: 0.7222222222222222}
- {id: 5, label: BODY, length: 0.05971158325416651, volume: 0.11725100084920537, height: 0.6169098391320614}
- {id: 6, label: HEAD_UPARM, length: 0.10474805698699313, volume: 0.1862792672570666,
  height: 0.8825102880658436}
- {id: 7, label: LEG_A, length: 0.23334558371563333, volume: 0.2329855635084314, height: 0.2725194330132602}
- {id: 8, label: LOWARM_B, length: 0.07641134882438184, volume: 0.06132476040276598,
  height: 0.6837154614932391}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 7]
- [5, 8]
