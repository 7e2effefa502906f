id: syn-2207
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1609076493962817, volume: 0.10959939531368104, height: 0.8616152450090744}
- {id: 1, label: LEG_B, length: 0.2399628678298027, volume: 0.24557823129251702, height: 0.414264828738513}
- {id: 2, label: BODY, length: 0.07335105557661, volume: 0.1615268329554044, height: 0.6845029239766082}
- {id: 3, label: HEAD, length: 0.13542665873008963, volume: 0.14028722600151172, height: 0.930921052631579}
- {id: 4, label: ARM_A, length: 0.16090764939628174, volume: 0.10468631897203325,
  height: 0.8611615245009075}
- {id: 5, label: LEG_A, length: 0.22944411907093432, volume: 0.2383219954648526, height: 0.27724897349757366}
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
