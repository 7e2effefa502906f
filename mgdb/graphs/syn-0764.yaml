id: syn-0764
topology: ARM+BODY+HEAD+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r+reach_side_l+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
  left_arm_pose: reach_side_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD, length: 0.03133827924477913, volume: 0.02031978680879414, height: 0.7882352941176471}
- {id: 1, label: HEAD, length: 0.057837857855063964, volume: 0.05118809682433934,
  height: 0.7584313725490196}
- {id: 2, label: HEAD_UPARM, length: 0.19286687114101378, volume: 0.1506773262269598,
  height: 0.7647058823529411}
- {id: 3, label: LOWBODY, length: 0.07660197946162167, volume: 0.18099045081057077,
  height: 0.5817927170868347}
- {id: 4, label: BODY, length: 0.025011220420295906, volume: 0.029980013324450373,
  height: 0.6768627450980391}
- {id: 5, label: LEG_B, length: 0.21541700648821804, volume: 0.23051299133910727,
  height: 0.34668786433492316}
- {id: 6, label: ARM_A, length: 0.15543359447723187, volume: 0.07939151676660006,
  height: 0.8527903469079938}
- {id: 7, label: LEG_A, length: 0.24549319091177574, volume: 0.25693981789917836,
  height: 0.226115978306216}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [5, 7]
