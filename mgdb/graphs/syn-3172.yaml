id: syn-3172
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l+walk_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
  left_arm_pose: walk_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.19391678143616856, volume: 0.16243730818175015,
  height: 0.7085835835835835}
- {id: 1, label: LEG_B, length: 0.23309389161866778, volume: 0.20330863088554535,
  height: 0.24753823591032892}
- {id: 2, label: UNLABELED, length: 0.014825775119423946, volume: 0.0068867430196871025,
  height: 0.5255255255255254}
- {id: 3, label: BODY, length: 0.0711699910251709, volume: 0.16632981510592112, height: 0.6494435612082671}
- {id: 4, label: HEAD, length: 0.07562134237522898, volume: 0.11677520772512913, height: 0.8910969793322733}
- {id: 5, label: LEG_A, length: 0.22462526598145158, volume: 0.24170970881053974,
  height: 0.27602070155261654}
- {id: 6, label: ARM_A, length: 0.12109679625332026, volume: 0.09312074257055171,
  height: 0.7291666666666667}
- {id: 7, label: UNLABELED, length: 0.014310516326614283, volume: 0.001796541657309679,
  height: 0.5844594594594594}
- {id: 8, label: UNLABELED, length: 0.05133963986395365, volume: 0.007635302043566135,
  height: 0.5202702702702703}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
