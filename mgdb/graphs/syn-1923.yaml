id: syn-1923
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat+arms_raised+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
  left_arm_pose: arms_raised
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.2560919658619178, volume: 0.26523813811110114, height: 0.20662100456621008}
- {id: 1, label: ARM_B, length: 0.11768533864423933, volume: 0.09489511119114075,
  height: 0.5291997116077867}
- {id: 2, label: BODY, length: 0.06602335783089774, volume: 0.11884397226973982, height: 0.4924481910783281}
- {id: 3, label: UNLABELED, length: 0.013676574267310854, volume: 0.00585216530116143,
  height: 0.589041095890411}
- {id: 4, label: HEAD_UPARM, length: 0.09822488990441963, volume: 0.15728819663275415,
  height: 0.7191780821917809}
- {id: 5, label: LEG_A, length: 0.2554937889670607, volume: 0.2570451066894751, height: 0.20624048706240491}
- {id: 6, label: ARM_A, length: 0.19280408452415398, volume: 0.10083730980462771,
  height: 0.7949624392399468}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
