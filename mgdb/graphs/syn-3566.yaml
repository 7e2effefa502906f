id: syn-3566
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_l+arm_raised_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_l
  left_arm_pose: arm_raised_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02115772662459707, volume: 0.0013831258644536654,
  height: 0.6063157894736841}
- {id: 1, label: UNLABELED, length: 0.015776616528359398, volume: 0.000841902700102231,
  height: 0.613157894736842}
- {id: 2, label: ARM_B, length: 0.18685540429632144, volume: 0.11479944674965423,
  height: 0.6752963489805597}
- {id: 3, label: LEG_B, length: 0.21619907629996282, volume: 0.23928077455048413,
  height: 0.23752860411899318}
- {id: 4, label: LOWBODY, length: 0.06882739178892835, volume: 0.17367249984966024,
  height: 0.5530701754385965}
- {id: 5, label: BODY, length: 0.019146410550648578, volume: 0.027421973660472672,
  height: 0.6570175438596492}
- {id: 6, label: LEG_A, length: 0.2329146553191842, volume: 0.23801792050033077, height: 0.21362229102167177}
- {id: 7, label: HEAD, length: 0.083231704591304, volume: 0.12237657105057431, height: 0.7631578947368421}
- {id: 8, label: ARM_A, length: 0.15589101400069397, volume: 0.08220578507426785,
  height: 0.8368421052631578}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
