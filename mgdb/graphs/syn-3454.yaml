id: syn-3454
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1924584288513168, volume: 0.09858410199165735, height: 0.8380074786324784}
- {id: 1, label: LEG_B, length: 0.198489483604775, volume: 0.26737559485341633, height: 0.24888392857142852}
- {id: 2, label: BODY, length: 0.07717550646758889, volume: 0.04682451089830209, height: 0.6716008771929824}
- {id: 3, label: LOWBODY, length: 0.05400823118656923, volume: 0.11579813171964044,
  height: 0.5801282051282053}
- {id: 4, label: HEAD, length: 0.08692043743365839, volume: 0.1215557252805358, height: 0.8582785087719298}
- {id: 5, label: LEG_A, length: 0.20394271937277964, volume: 0.2550966453204864, height: 0.24888392857142852}
- {id: 6, label: ARM_A, length: 0.18700519308331215, volume: 0.09476528993596145,
  height: 0.8384081196581193}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
