id: syn-0175
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.18215939177994364, volume: 0.09859154929577466,
  height: 0.756164383561644}
- {id: 1, label: LEG_B, length: 0.31805461101566534, volume: 0.25847392044575146,
  height: 0.26900933095096274}
- {id: 2, label: BODY_ARM, length: 0.10865267101839282, volume: 0.23634112366506735,
  height: 0.6912100456621005}
- {id: 3, label: HEAD_UPARM, length: 0.10293367186918602, volume: 0.1617396687819223,
  height: 0.8972602739726028}
- {id: 4, label: LEG_A, length: 0.2881996543168122, volume: 0.2448537378114843, height: 0.44694498804087845}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
