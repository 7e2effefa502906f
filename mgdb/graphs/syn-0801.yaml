id: syn-0801
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat+hands_on_head+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
  left_arm_pose: hands_on_head
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_A, length: 0.1964972469512967, volume: 0.10045613662883209, height: 0.7922794117647057}
- {id: 1, label: LEG_B, length: 0.22347741158365322, volume: 0.25639121671793785,
  height: 0.22497106481481483}
- {id: 2, label: BODY, length: 0.06827697004396699, volume: 0.15996605494855204, height: 0.5316506410256409}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.28805596010085105, volume: 0.2246738092712422,
  height: 0.7940972222222222}
- {id: 4, label: LEG_A, length: 0.22369241132023204, volume: 0.2585127824334359, height: 0.22987049549549554}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
