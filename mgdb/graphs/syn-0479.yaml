id: syn-0479
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.10042331394093178, volume: 0.07101104135094176,
  height: 0.7009132420091325}
- {id: 1, label: HEAD_UPARM, length: 0.10289618579696663, volume: 0.1770946092227755,
  height: 0.8900080580177276}
- {id: 2, label: LEG_B, length: 0.25963398518728853, volume: 0.2513531067330591, height: 0.275353084846554}
- {id: 3, label: LOWBODY, length: 0.0579601823380389, volume: 0.044165403767049145,
  height: 0.6155251141552512}
- {id: 4, label: BODY, length: 0.048401389968675476, volume: 0.05401602078371942,
  height: 0.7188926940639271}
- {id: 5, label: ARM_A, length: 0.13569874906296198, volume: 0.12361983113227971,
  height: 0.7406600249066004}
- {id: 6, label: LOWBODY, length: 0.049201084363410266, volume: 0.08161939813812513,
  height: 0.6090182648401826}
- {id: 7, label: LEG_A, length: 0.24578510934172637, volume: 0.19712058887205022,
  height: 0.2678843226788432}
edges:
- [0, 1]
- [0, 4]
- [0, 5]
- [1, 4]
- [1, 5]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [6, 7]
