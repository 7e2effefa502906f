id: syn-3520
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+kick_r+t_pose+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: kick_r
  left_arm_pose: t_pose
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.10095972281956138, volume: 0.09467099723324914,
  height: 0.8303405572755417}
- {id: 1, label: UNLABELED, length: 0.029216924622353372, volume: 0.0031877781787561653,
  height: 0.9235294117647059}
- {id: 2, label: HEAD_UPARM, length: 0.16734387899589234, volume: 0.1440514856249248,
  height: 0.9202614379084968}
- {id: 3, label: LEG_B, length: 0.21670553074043442, volume: 0.24106820642367374,
  height: 0.3885088919288645}
- {id: 4, label: LOWBODY, length: 0.06693865701519763, volume: 0.16588475881150008,
  height: 0.6470588235294117}
- {id: 5, label: BODY, length: 0.01072281112595751, volume: 0.010405389149524841,
  height: 0.7529411764705882}
- {id: 6, label: LEG_A, length: 0.22892113044811127, volume: 0.24197040779501985,
  height: 0.2602076124567474}
- {id: 7, label: ARM_A, length: 0.1791913442324921, volume: 0.09876097678335138, height: 0.8259426847662141}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
