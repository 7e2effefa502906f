id: syn-0279
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat+walk_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
  left_arm_pose: walk_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10334460493909067, volume: 0.09674149167270094,
  height: 0.6346749226006192}
- {id: 1, label: LEG_B, length: 0.26324443519205215, volume: 0.2622737146994931, height: 0.24921277552856494}
- {id: 2, label: LOWBODY, length: 0.0752834835890726, volume: 0.15249818971759593,
  height: 0.587719298245614}
- {id: 3, label: BODY, length: 0.01581747057329564, volume: 0.014627081824764663,
  height: 0.7192982456140351}
- {id: 4, label: HEAD_UPARM, length: 0.09575029366748333, volume: 0.14265025343953658,
  height: 0.868421052631579}
- {id: 5, label: LEG_A, length: 0.2482895268787591, volume: 0.2456191165821868, height: 0.2442289935364727}
- {id: 6, label: ARM_A, length: 0.19827018516024658, volume: 0.08559015206372193,
  height: 0.5921052631578947}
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
