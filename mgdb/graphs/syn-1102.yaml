id: syn-1102
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat+arms_raised+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
  left_arm_pose: arms_raised
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.09780902163172661, volume: 0.10872122332381114,
  height: 0.5300653594771241}
- {id: 1, label: LEG_B, length: 0.2659905614136376, volume: 0.26861031759368176, height: 0.2070747217806042}
- {id: 2, label: LOWBODY, length: 0.05175408942536069, volume: 0.07670979667282811,
  height: 0.478921568627451}
- {id: 3, label: LEG_A, length: 0.26496210025837047, volume: 0.2621408166694673, height: 0.20588235294117652}
- {id: 4, label: BODY, length: 0.04409689789014323, volume: 0.06385481431692153, height: 0.5955882352941176}
- {id: 5, label: HEAD_UPARM, length: 0.0910248612478857, volume: 0.13896824063182658,
  height: 0.7419467787114846}
- {id: 6, label: ARM_A, length: 0.18436246813287568, volume: 0.08099479079146363,
  height: 0.8163650075414782}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
