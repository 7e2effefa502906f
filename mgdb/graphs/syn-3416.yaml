id: syn-3416
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.23129901329598382, volume: 0.25940674053554946,
  height: 0.20054200542005418}
- {id: 1, label: ARM_B, length: 0.1831807417840549, volume: 0.11461218836565099, height: 0.5576923076923076}
- {id: 2, label: LOWBODY, length: 0.058050156861340185, volume: 0.1331948291782087,
  height: 0.4865220249835634}
- {id: 3, label: LEG_A, length: 0.24436990260199506, volume: 0.26621652816251157,
  height: 0.20431420431420425}
- {id: 4, label: BODY, length: 0.0249790562006035, volume: 0.032490766389658365, height: 0.5897435897435896}
- {id: 5, label: HEAD, length: 0.08851636019208134, volume: 0.11784395198522625, height: 0.7179487179487178}
- {id: 6, label: ARM_A, length: 0.16960476906394134, volume: 0.07623499538319484,
  height: 0.8076923076923077}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
