id: syn-0117
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16353815803332622, volume: 0.09993714644877434,
  height: 0.7430555555555556}
- {id: 1, label: LEG_B, length: 0.2451418723114852, volume: 0.21888749214330605, height: 0.26422764227642276}
- {id: 2, label: BODY, length: 0.09746191009818134, volume: 0.23161533626649905, height: 0.6604938271604938}
- {id: 3, label: LEG_A, length: 0.2568446608748273, volume: 0.24984286612193587, height: 0.25966183574879215}
- {id: 4, label: HEAD, length: 0.07768044945136947, volume: 0.10480829666876176, height: 0.901851851851852}
- {id: 5, label: ARM_A, length: 0.15933294923081043, volume: 0.09490886235072282,
  height: 0.7488888888888889}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
