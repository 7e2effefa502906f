id: syn-1438
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1784557606998243, volume: 0.09935678116874232, height: 0.8609381486093814}
- {id: 1, label: LEG_B, length: 0.223722913451076, volume: 0.2713836047625565, height: 0.4261053569439804}
- {id: 2, label: LOWBODY, length: 0.08013072999873252, volume: 0.19830299712604355,
  height: 0.698021308980213}
- {id: 3, label: BODY, length: 0.013101391325932932, volume: 0.01655946352812372,
  height: 0.8082191780821918}
- {id: 4, label: HEAD, length: 0.10490236091763132, volume: 0.10962091145476942, height: 0.9354207436399219}
- {id: 5, label: LEG_A, length: 0.23393115263452477, volume: 0.23155877925277135,
  height: 0.2645606187680552}
- {id: 6, label: ARM_A, length: 0.16575569097227807, volume: 0.07321746270699331,
  height: 0.8643393725143612}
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
