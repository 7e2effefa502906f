id: syn-4114
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:960
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 960
nodes:
- {id: 0, label: ARM_B, length: 0.1717427873293651, volume: 0.09814789779640395, height: 0.6527777777777778}
- {id: 1, label: BODY, length: 0.08159372528192353, volume: 0.19359199675544142, height: 0.6537037037037037}
- {id: 2, label: HEAD, length: 0.0943210209934133, volume: 0.11585778018115453, height: 0.8880718954248364}
- {id: 3, label: LEG_B, length: 0.23771630809857766, volume: 0.24307151547924835,
  height: 0.25978535353535365}
- {id: 4, label: ARM_A, length: 0.16741557087459924, volume: 0.10031093686629716,
  height: 0.7114197530864198}
- {id: 5, label: LEG_A, length: 0.24721058742212118, volume: 0.24901987292145467,
  height: 0.2948717948717948}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
