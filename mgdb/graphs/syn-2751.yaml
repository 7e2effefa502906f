id: syn-2751
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10706749219528368, volume: 0.09595806874307027,
  height: 0.646875}
- {id: 1, label: LEG_B, length: 0.23971540525728596, volume: 0.24584215300876927,
  height: 0.24575407608695646}
- {id: 2, label: LOWBODY, length: 0.061700463273084726, volume: 0.05543795988307631,
  height: 0.5110677083333334}
- {id: 3, label: BODY, length: 0.06330104304426552, volume: 0.10815441991734705, height: 0.6021205357142858}
- {id: 4, label: HEAD_UPARM, length: 0.08545724850679429, volume: 0.14968249168430603,
  height: 0.8663194444444445}
- {id: 5, label: LEG_A, length: 0.24913289701980504, volume: 0.24443100493901826,
  height: 0.24473505434782603}
- {id: 6, label: ARM_A, length: 0.19362545070348086, volume: 0.10049390182441288,
  height: 0.8088942307692307}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
