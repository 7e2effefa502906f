id: syn-3045
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17425977398900608, volume: 0.10686675761709868,
  height: 0.5990168539325843}
- {id: 1, label: LEG_B, length: 0.2508495786837867, volume: 0.25420645748067305, height: 0.2158135663753641}
- {id: 2, label: BODY, length: 0.07524521072219784, volume: 0.18296195240260724, height: 0.539546155540868}
- {id: 3, label: HEAD, length: 0.08336887713913148, volume: 0.12066090647263908, height: 0.7409120951751486}
- {id: 4, label: ARM_A, length: 0.19065860643743246, volume: 0.1020160679096559, height: 0.8302459763133921}
- {id: 5, label: LEG_A, length: 0.2256179530284454, volume: 0.23328785811732605, height: 0.2248005210877708}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
