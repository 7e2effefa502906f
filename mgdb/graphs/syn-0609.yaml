id: syn-0609
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_C, length: 0.2725854169075958, volume: 0.20309003729355357, height: 0.795738203957382}
- {id: 1, label: LEG_B, length: 0.21860632051540357, volume: 0.22418753329781568,
  height: 0.40367765025299274}
- {id: 2, label: LOWBODY, length: 0.06391445440472272, volume: 0.048161960575386256,
  height: 0.6929223744292238}
- {id: 3, label: BODY, length: 0.038820607201297964, volume: 0.02717101758124667,
  height: 0.8569254185692542}
- {id: 4, label: LOWBODY, length: 0.03803726044232348, volume: 0.05625998934469899,
  height: 0.7345890410958903}
- {id: 5, label: LOWBODY, length: 0.019410303600648993, volume: 0.010442194992008524,
  height: 0.8253424657534247}
- {id: 6, label: HEAD, length: 0.05929785723222419, volume: 0.10346297282898242, height: 0.9246575342465753}
- {id: 7, label: LOWBODY, length: 0.042540387467633355, volume: 0.08438998401704849,
  height: 0.6358447488584474}
- {id: 8, label: LEG_A, length: 0.24678739222815, volume: 0.24283431006925946, height: 0.263285728164772}
edges:
- [0, 4]
- [0, 5]
- [1, 7]
- [1, 8]
- [2, 4]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [7, 8]
