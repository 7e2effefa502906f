id: syn-2775
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat+arms_raised+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
  left_arm_pose: arms_raised
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1517769728509914, volume: 0.09259829586284776, height: 0.5296981499513144}
- {id: 1, label: LEG_B, length: 0.24705069315316175, volume: 0.26311466995175037,
  height: 0.19867914144193718}
- {id: 2, label: BODY, length: 0.01191819605909798, volume: 0.014680217636792938,
  height: 0.5949367088607594}
- {id: 3, label: HEAD, length: 0.07923105116204965, volume: 0.10912637306231393, height: 0.7088607594936708}
- {id: 4, label: LOWBODY, length: 0.06669653820294125, volume: 0.1707216918180885,
  height: 0.4873417721518987}
- {id: 5, label: LEG_A, length: 0.2532200053998825, volume: 0.24976901755466585, height: 0.1986791414419372}
- {id: 6, label: ARM_A, length: 0.19010654317187542, volume: 0.0999897341135407, height: 0.78625678119349}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
