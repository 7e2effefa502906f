id: syn-1521
topology: ARM+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r+a_pose+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
  left_arm_pose: a_pose
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: LEG_B, length: 0.22381724512666895, volume: 0.23611666000799042,
  height: 0.3893459915611814}
- {id: 1, label: HEAD_UPARM, length: 0.2539908764134986, volume: 0.2105473431881742,
  height: 0.8910291689598238}
- {id: 2, label: BODY, length: 0.07805353379228494, volume: 0.20189106405646556, height: 0.6711342764954084}
- {id: 3, label: LEG_A, length: 0.24620212732444471, volume: 0.25529364762285256,
  height: 0.25071729957805905}
- {id: 4, label: ARM_A, length: 0.17117026002217578, volume: 0.09495272339858836,
  height: 0.7245744216499344}
- {id: 5, label: UNLABELED, length: 0.026765957320926966, volume: 0.0011985617259288855,
  height: 0.5594936708860758}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
