id: syn-0613
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.19003142711990367, volume: 0.13407946278679353,
  height: 0.9054166666666666}
- {id: 1, label: LEG_B, length: 0.25983860316000584, volume: 0.26200335758254056,
  height: 0.26277777777777783}
- {id: 2, label: BODY, length: 0.0688912161995368, volume: 0.1548964745383324, height: 0.6609523809523808}
- {id: 3, label: HEAD, length: 0.07764219474558702, volume: 0.08047006155567993, height: 0.8657777777777779}
- {id: 4, label: LEG_A, length: 0.21356513165506302, volume: 0.24006715165081144,
  height: 0.44166666666666665}
- {id: 5, label: ARM_A, length: 0.19003142711990367, volume: 0.1284834918858422, height: 0.9054166666666666}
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
