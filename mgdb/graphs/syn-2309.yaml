id: syn-2309
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.037277632400307674, volume: 0.003589590188453485,
  height: 0.7047619047619048}
- {id: 1, label: UNLABELED, length: 0.02380700440360235, volume: 0.0011965300628178283,
  height: 0.7066666666666667}
- {id: 2, label: ARM_A, length: 0.16247592106942726, volume: 0.11097816332635357,
  height: 0.819111111111111}
- {id: 3, label: LEG_B, length: 0.24501008299197374, volume: 0.24020341011067903,
  height: 0.4197883597883598}
- {id: 4, label: BODY, length: 0.08017148890123547, volume: 0.1823212683218666, height: 0.6994444444444445}
- {id: 5, label: HEAD_UPARM, length: 0.2138535285917874, volume: 0.22659288064612623,
  height: 0.95015873015873}
- {id: 6, label: LEG_A, length: 0.2374043416416661, volume: 0.23511815734370325, height: 0.2809456264775413}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
