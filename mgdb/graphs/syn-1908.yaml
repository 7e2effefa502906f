id: syn-1908
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_l+rest+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_l
  left_arm_pose: rest
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.183466364230492, volume: 0.1026262234712666, height: 0.8463821892393321}
- {id: 1, label: LEG_B, length: 0.26023932066125716, volume: 0.257001647446458, height: 0.2643239113827349}
- {id: 2, label: BODY, length: 0.08288151347737072, volume: 0.17656749685047, height: 0.6826298701298701}
- {id: 3, label: HEAD, length: 0.07979644568623075, volume: 0.12520593080724876, height: 0.9017857142857142}
- {id: 4, label: LEG_A, length: 0.2192113964308968, volume: 0.2415931776334916, height: 0.4515938606847698}
- {id: 5, label: ARM_A, length: 0.17440495951375276, volume: 0.09700552379106503,
  height: 0.738404452690167}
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
