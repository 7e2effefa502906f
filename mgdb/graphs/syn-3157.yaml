id: syn-3157
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l+arms_forward+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
  left_arm_pose: arms_forward
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.1903847046262537, volume: 0.16628873771730915, height: 0.7085835835835835}
- {id: 1, label: LEG_B, length: 0.2317614138784015, volume: 0.20491307634164777, height: 0.24753823591032892}
- {id: 2, label: UNLABELED, length: 0.014741023798007315, volume: 0.006953892668178382,
  height: 0.5255255255255254}
- {id: 3, label: HEAD, length: 0.0811384877655484, volume: 0.12040816326530612, height: 0.8910969793322733}
- {id: 4, label: BODY, length: 0.0724768606117383, volume: 0.1634920634920635, height: 0.6494435612082671}
- {id: 5, label: LEG_A, length: 0.22334119901280125, volume: 0.24368858654572942,
  height: 0.27602070155261654}
- {id: 6, label: ARM_A, length: 0.1861563103072496, volume: 0.09425547996976569, height: 0.8310810810810809}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
