id: syn-0392
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat+head_on_shoulder_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_A, length: 0.20202043938177816, volume: 0.10545129579982127,
  height: 0.7954144620811286}
- {id: 1, label: LEG_B, length: 0.2561333970848568, volume: 0.2561811140899613, height: 0.22096908939014195}
- {id: 2, label: BODY, length: 0.07526971956788586, volume: 0.18319928507596067, height: 0.5403880070546736}
- {id: 3, label: LEG_A, length: 0.24828831775528726, volume: 0.24232946082812032,
  height: 0.22096908939014195}
- {id: 4, label: HEAD_UPARM, length: 0.218288126210192, volume: 0.2128388442061364,
  height: 0.8066515495086923}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
