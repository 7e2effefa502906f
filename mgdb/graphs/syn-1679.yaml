id: syn-1679
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat+head_on_shoulder_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_A, length: 0.19356182217095963, volume: 0.10369246332827517,
  height: 0.8002079619726679}
- {id: 1, label: LEG_B, length: 0.23552542167241233, volume: 0.2526555386949924, height: 0.21705426356589144}
- {id: 2, label: BODY, length: 0.08285552403286978, volume: 0.20005058168942846, height: 0.5460487225193107}
- {id: 3, label: LEG_A, length: 0.23885540032875904, volume: 0.23963075366717254,
  height: 0.21705426356589144}
- {id: 4, label: HEAD_UPARM, length: 0.24920183179499933, volume: 0.20397066262013155,
  height: 0.8216690716690714}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
