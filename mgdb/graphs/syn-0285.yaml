id: syn-0285
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r+walk_r+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
  left_arm_pose: walk_r
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.23224971501765787, volume: 0.23603053435114504,
  height: 0.40169602087410305}
- {id: 1, label: ARM_B, length: 0.15563226192455876, volume: 0.1016793893129771, height: 0.7153067301965456}
- {id: 2, label: BODY, length: 0.07376408051743073, volume: 0.18198473282442748, height: 0.6784083496412262}
- {id: 3, label: HEAD, length: 0.09246046414001195, volume: 0.12244274809160305, height: 0.896404109589041}
- {id: 4, label: LEG_A, length: 0.2800364952432614, volume: 0.2603053435114504, height: 0.26900933095096274}
- {id: 5, label: ARM_A, length: 0.16585698315707934, volume: 0.09755725190839695,
  height: 0.7052054794520548}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
