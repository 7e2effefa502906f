id: syn-3561
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+kick_r+arms_forward+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: kick_r
  left_arm_pose: arms_forward
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.09967171075006538, volume: 0.09301341714009428,
  height: 0.8352941176470586}
- {id: 1, label: UNLABELED, length: 0.02287031477570214, volume: 0.003142753535597728,
  height: 0.9223529411764706}
- {id: 2, label: HEAD_UPARM, length: 0.1693111188691436, volume: 0.1518796083645594,
  height: 0.919934640522876}
- {id: 3, label: LEG_B, length: 0.21880789570457043, volume: 0.24368427414480845,
  height: 0.3885088919288645}
- {id: 4, label: BODY, length: 0.0714159266281174, volume: 0.1666868125226641, height: 0.6477508650519032}
- {id: 5, label: LEG_A, length: 0.231142004841857, volume: 0.2429590233289013, height: 0.2602076124567474}
- {id: 6, label: ARM_A, length: 0.18678102843054403, volume: 0.09863411096337484,
  height: 0.8184419713831479}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
