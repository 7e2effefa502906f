id: syn-1364
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.05017767208439912, volume: 0.010257093379512455,
  height: 0.8167388167388167}
- {id: 1, label: ARM_B, length: 0.047924754554689745, volume: 0.059677634208072455,
  height: 0.7751623376623376}
- {id: 2, label: BODY, length: 0.04747746969703883, volume: 0.021180231783668572,
  height: 0.7968460111317254}
- {id: 3, label: LEG_B, length: 0.25259920605967057, volume: 0.2317836685759957, height: 0.2738325504282951}
- {id: 4, label: LOWBODY, length: 0.015853261979353044, volume: 0.012521646463300918,
  height: 0.79004329004329}
- {id: 5, label: LOWARM_A, length: 0.041461041763351365, volume: 0.05248434794192087,
  height: 0.7282003710575139}
- {id: 6, label: HEAD_UPARM, length: 0.08582809166123416, volume: 0.14040229119488476,
  height: 0.9025974025974025}
- {id: 7, label: LOWBODY, length: 0.05292298890897, volume: 0.10057279872119354, height: 0.6298701298701298}
- {id: 8, label: ARM_A, length: 0.04354989097350901, volume: 0.07526308778473423,
  height: 0.8133116883116882}
- {id: 9, label: LEG_A, length: 0.2716750484142279, volume: 0.2433728520047955, height: 0.3184769775678867}
- {id: 10, label: LOWARM_B, length: 0.09053057390355619, volume: 0.05248434794192087,
  height: 0.7168831168831169}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 7]
- [3, 9]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 7]
- [5, 10]
- [6, 8]
- [7, 9]
- [7, 10]
