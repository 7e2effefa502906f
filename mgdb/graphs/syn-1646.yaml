id: syn-1646
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l+upper_arm_on_body_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LEG_B, length: 0.245378425340637, volume: 0.1925231210108115, height: 0.2411542425283408}
- {id: 1, label: ARM_B, length: 0.2116398848029984, volume: 0.15227302331639964, height: 0.6858602595967963}
- {id: 2, label: UNLABELED, length: 0.01404471473840739, volume: 0.008597108245408363,
  height: 0.5070422535211269}
- {id: 3, label: BODY, length: 0.07387101351097239, volume: 0.1600885762667709, height: 0.6143527833668679}
- {id: 4, label: LEG_A, length: 0.25081576919641424, volume: 0.23733229125960664,
  height: 0.2861715749039693}
- {id: 5, label: HEAD_UPARM, length: 0.10179863899910564, volume: 0.16373583431027747,
  height: 0.8722510501606128}
- {id: 6, label: ARM_A, length: 0.102451553411465, volume: 0.08545004559072555, height: 0.6773604590506}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
