id: syn-2914
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1596039027585664, volume: 0.09062564955310747, height: 0.7119428090832631}
- {id: 1, label: BODY, length: 0.011177433577265434, volume: 0.014549989607150279,
  height: 0.7926829268292683}
- {id: 2, label: LEG_B, length: 0.22946430297143067, volume: 0.24672625233839116,
  height: 0.41047671840354766}
- {id: 3, label: HEAD, length: 0.07883636149585867, volume: 0.1104759925171482, height: 0.9024390243902439}
- {id: 4, label: LOWBODY, length: 0.06813980437775102, volume: 0.17013094990646435,
  height: 0.6829268292682926}
- {id: 5, label: ARM_A, length: 0.1939979417628747, volume: 0.14737060902099355, height: 0.7412656558998023}
- {id: 6, label: LOWBODY, length: 0.016385288552544012, volume: 0.016628559551028894,
  height: 0.573170731707317}
- {id: 7, label: LEG_A, length: 0.2423949645037091, volume: 0.2034919975057161, height: 0.2584887613582018}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
