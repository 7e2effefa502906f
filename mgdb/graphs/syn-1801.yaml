id: syn-1801
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.16171457377032483, volume: 0.09833641404805915,
  height: 0.7921545667447305}
- {id: 1, label: LEG_B, length: 0.23236283622652218, volume: 0.2633086876155268, height: 0.2526989204318273}
- {id: 2, label: LOWBODY, length: 0.06556910868079613, volume: 0.047134935304990744,
  height: 0.5281030444964872}
- {id: 3, label: UNLABELED, length: 0.012305527906402483, volume: 0.0029574861367837333,
  height: 0.4918032786885246}
- {id: 4, label: BODY, length: 0.05938774909543745, volume: 0.12356746765249536, height: 0.6078184110970996}
- {id: 5, label: HEAD, length: 0.08477385597704355, volume: 0.11672828096118298, height: 0.8678881388621025}
- {id: 6, label: LEG_A, length: 0.22854158453758336, volume: 0.2516635859519408, height: 0.24707259953161592}
- {id: 7, label: ARM_A, length: 0.1553447638058898, volume: 0.09630314232902032, height: 0.7915690866510539}
edges:
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
