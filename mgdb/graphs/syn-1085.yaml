id: syn-1085
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_r+rest+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_r
  left_arm_pose: rest
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02749310116465414, volume: 0.0007191011235955058,
  height: 0.9876543209876543}
- {id: 1, label: ARM_B, length: 0.18811445605467805, volume: 0.10705617977528092,
  height: 0.8322440087145971}
- {id: 2, label: LEG_B, length: 0.2035346535046494, volume: 0.22507865168539332, height: 0.41195581546458754}
- {id: 3, label: BODY, length: 0.07420882397277606, volume: 0.1582921348314607, height: 0.6181069958847738}
- {id: 4, label: LEG_A, length: 0.2441203977345114, volume: 0.27883146067415737, height: 0.260047281323877}
- {id: 5, label: HEAD, length: 0.08463684947779275, volume: 0.12422471910112362, height: 0.8202160493827161}
- {id: 6, label: ARM_A, length: 0.17789171809093815, volume: 0.10579775280898877,
  height: 0.6723985890652558}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
