id: syn-0290
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_r+walk_r+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_r
  left_arm_pose: walk_r
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2884656266670372, volume: 0.24632352941176472, height: 0.44694498804087845}
- {id: 1, label: BODY_ARM, length: 0.09201802103460235, volume: 0.22855392156862747,
  height: 0.6843226788432267}
- {id: 2, label: HEAD_UPARM, length: 0.10990032205580931, volume: 0.17248774509803924,
  height: 0.8904109589041096}
- {id: 3, label: LEG_A, length: 0.3183481357688168, volume: 0.2558210784313726, height: 0.26900933095096274}
- {id: 4, label: ARM_A, length: 0.19126789447373438, volume: 0.09681372549019608,
  height: 0.7052054794520548}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
