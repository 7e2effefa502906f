id: syn-1543
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat+arms_raised+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
  left_arm_pose: arms_raised
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10569439605275528, volume: 0.09790209790209792,
  height: 0.5331790123456791}
- {id: 1, label: LEG_B, length: 0.2561622669165053, volume: 0.2628099173553719, height: 0.19864341085271317}
- {id: 2, label: LOWBODY, length: 0.0774608221971221, volume: 0.1565162110616656,
  height: 0.4861111111111111}
- {id: 3, label: BODY, length: 0.020990068035019068, volume: 0.019961856325492692,
  height: 0.6041666666666667}
- {id: 4, label: HEAD_UPARM, length: 0.09145420088713481, volume: 0.13159567705022251,
  height: 0.7361111111111112}
- {id: 5, label: LEG_A, length: 0.2634057727371194, volume: 0.2441195168467896, height: 0.19896640826873382}
- {id: 6, label: ARM_A, length: 0.18483247317434412, volume: 0.08709472345835982,
  height: 0.7948028673835125}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
