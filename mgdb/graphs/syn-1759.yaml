id: syn-1759
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.10387150451965373, volume: 0.08240740740740742,
  height: 0.694078947368421}
- {id: 1, label: BODY, length: 0.049687244770522145, volume: 0.061666666666666675,
  height: 0.6988304093567249}
- {id: 2, label: LOWBODY, length: 0.041249581732507055, volume: 0.03490740740740741,
  height: 0.6151315789473684}
- {id: 3, label: HEAD_UPARM, length: 0.10095554756994922, volume: 0.1752777777777778,
  height: 0.8874269005847951}
- {id: 4, label: LEG_B, length: 0.2782067743476493, volume: 0.2561111111111112, height: 0.28918128654970754}
- {id: 5, label: LOWBODY, length: 0.03811421732183918, volume: 0.05870370370370371,
  height: 0.6052631578947368}
- {id: 6, label: ARM_A, length: 0.14208880605513277, volume: 0.11537037037037037,
  height: 0.7316933638443934}
- {id: 7, label: LEG_A, length: 0.24582632368274665, volume: 0.21555555555555556,
  height: 0.26483762597984317}
edges:
- [0, 1]
- [0, 3]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
