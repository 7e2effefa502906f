id: syn-1164
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l+knee_raised_r+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
  left_arm_pose: knee_raised_r
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.16726239314384228, volume: 0.10730474198047418,
  height: 0.6407960199004974}
- {id: 1, label: BODY, length: 0.07952534552575749, volume: 0.19307880055788004, height: 0.6424543946932005}
- {id: 2, label: UNLABELED, length: 0.01714168316727594, volume: 0.004358437935843793,
  height: 0.7744610281923714}
- {id: 3, label: HEAD, length: 0.06941419955866163, volume: 0.13049163179916318, height: 0.8955223880597014}
- {id: 4, label: LEG_B, length: 0.2534404748055811, volume: 0.24869246861924685, height: 0.2672005824535857}
- {id: 5, label: LEG_A, length: 0.2363582838505527, volume: 0.21931659693165967, height: 0.28139788860575166}
- {id: 6, label: ARM_A, length: 0.17685761994832883, volume: 0.0967573221757322, height: 0.8091799069170278}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 6]
- [4, 5]
