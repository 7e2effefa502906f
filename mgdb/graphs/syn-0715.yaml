id: syn-0715
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+walk_r+knee_raised_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: walk_r
  left_arm_pose: knee_raised_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19635963168757126, volume: 0.1025727826675694, height: 0.8746031746031749}
- {id: 1, label: LEG_B, length: 0.24729922929632833, volume: 0.2445271947641616, height: 0.26666666666666655}
- {id: 2, label: LOWBODY, length: 0.08496206945278012, volume: 0.2184608440532611,
  height: 0.6666666666666666}
- {id: 3, label: BODY, length: 0.012567835181259734, volume: 0.013540961408259986,
  height: 0.7916666666666666}
- {id: 4, label: HEAD, length: 0.07466298972053508, volume: 0.11611374407582938, height: 0.9027777777777778}
- {id: 5, label: LEG_A, length: 0.23774417093110653, volume: 0.21958925750394942,
  height: 0.2777777777777778}
- {id: 6, label: ARM_A, length: 0.14640407373041892, volume: 0.08519521552696908,
  height: 0.7688888888888891}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
