id: syn-2439
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+t_pose+lunge_l+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: t_pose
  left_arm_pose: lunge_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16573870452902054, volume: 0.10675051140237897,
  height: 0.8470418470418473}
- {id: 1, label: UNLABELED, length: 0.011340088563502434, volume: 0.008030911432684295,
  height: 0.7662337662337662}
- {id: 2, label: HEAD, length: 0.09132368365332, volume: 0.131525115539056, height: 0.8954203691045793}
- {id: 3, label: LEG_B, length: 0.2300713967214312, volume: 0.24660959163572999, height: 0.2683982683982684}
- {id: 4, label: BODY, length: 0.05945200969855387, volume: 0.1643306311084173, height: 0.6623376623376622}
- {id: 5, label: ARM_A, length: 0.15810353252387008, volume: 0.10425032199409047,
  height: 0.863561725630691}
- {id: 6, label: LEG_A, length: 0.2300713967214312, volume: 0.23441169785589816, height: 0.2683982683982684}
- {id: 7, label: UNLABELED, length: 0.02157952911856288, volume: 0.0012122130464429124,
  height: 0.9166666666666666}
- {id: 8, label: UNLABELED, length: 0.032319658470307676, volume: 0.002879005985301917,
  height: 0.9171304885590601}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
