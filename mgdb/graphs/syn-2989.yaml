id: syn-2989
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 1
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1957424696629728, volume: 0.1072403390317483, height: 0.6821138211382113}
- {id: 1, label: LEG_B, length: 0.2401013057669131, volume: 0.2354546760522913, height: 0.2702056432329029}
- {id: 2, label: BODY, length: 0.042728415552210824, volume: 0.08777474500790115,
  height: 0.7139227642276423}
- {id: 3, label: LOWBODY, length: 0.04162407149738883, volume: 0.05415888521764114,
  height: 0.6168699186991871}
- {id: 4, label: LEG_A, length: 0.2532226463724277, volume: 0.2346645596896997, height: 0.29218516674962663}
- {id: 5, label: HEAD_UPARM, length: 0.10842408259577674, volume: 0.18574917396925728,
  height: 0.8839430894308944}
- {id: 6, label: ARM_A, length: 0.11815700855230986, volume: 0.09495762103146099,
  height: 0.6507936507936508}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
