id: syn-0161
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18403612139242892, volume: 0.09983411250188509,
  height: 0.7492925863044708}
- {id: 1, label: LEG_B, length: 0.24149854142639782, volume: 0.26059417885688435,
  height: 0.2442289935364727}
- {id: 2, label: BODY, length: 0.07208421103595032, volume: 0.19031820238274771, height: 0.5976608187134502}
- {id: 3, label: HEAD, length: 0.08076588110375843, volume: 0.10616799879354546, height: 0.8760233918128657}
- {id: 4, label: LEG_A, length: 0.23411567724148744, volume: 0.2462675312924144, height: 0.2442289935364727}
- {id: 5, label: ARM_A, length: 0.18749956779997717, volume: 0.096817976172523, height: 0.7487266553480475}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
