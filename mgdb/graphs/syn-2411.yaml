id: syn-2411
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+kick_r+knee_raised_r+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: kick_r
  left_arm_pose: knee_raised_r
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.24367193569716245, volume: 0.235081101471143, height: 0.3949156256848564}
- {id: 1, label: ARM_B, length: 0.14838859201155868, volume: 0.10999622783855151,
  height: 0.6923076923076922}
- {id: 2, label: HEAD, length: 0.09671511850390478, volume: 0.15020746887966804, height: 0.8903133903133903}
- {id: 3, label: BODY, length: 0.07113548875532329, volume: 0.14341757827235008, height: 0.6733821733821734}
- {id: 4, label: LEG_A, length: 0.25128396082257803, volume: 0.26012825348924934,
  height: 0.27653133903133903}
- {id: 5, label: ARM_A, length: 0.18880490420947266, volume: 0.1011693700490381, height: 0.8169070512820513}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
