id: syn-1556
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+t_pose+arm_raised_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: t_pose
  left_arm_pose: arm_raised_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.019652130972565362, volume: 0.0009534186870062653,
  height: 0.8194444444444444}
- {id: 1, label: ARM_B, length: 0.17083761523116034, volume: 0.09043857259602288,
  height: 0.7637992831541218}
- {id: 2, label: UNLABELED, length: 0.021147853815955273, volume: 0.0013620266957232363,
  height: 0.8311111111111111}
- {id: 3, label: LEG_B, length: 0.23535837854333483, volume: 0.24421138654317626,
  height: 0.22517006802721087}
- {id: 4, label: BODY, length: 0.08452163561720377, volume: 0.22500681013347862, height: 0.5839506172839506}
- {id: 5, label: HEAD, length: 0.07088898715006262, volume: 0.11318441841460093, height: 0.777037037037037}
- {id: 6, label: LEG_A, length: 0.23194618979618534, volume: 0.233587578316535, height: 0.22517006802721087}
- {id: 7, label: ARM_A, length: 0.16564720887353254, volume: 0.09125578861345683,
  height: 0.8309027777777778}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
