id: syn-1756
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18634059661537167, volume: 0.10086797624486067,
  height: 0.7481447124304268}
- {id: 1, label: LEG_B, length: 0.2427362399981091, volume: 0.2037460027409776, height: 0.2366522366522368}
- {id: 2, label: BODY, length: 0.11427833221157714, volume: 0.2719049794426679, height: 0.6499690785405071}
- {id: 3, label: LEG_A, length: 0.22852590122961594, volume: 0.1958885335769758, height: 0.26623376623376627}
- {id: 4, label: HEAD, length: 0.0934435990180198, volume: 0.1269986295111923, height: 0.9017857142857142}
- {id: 5, label: ARM_A, length: 0.13467533092730632, volume: 0.10059387848332572,
  height: 0.7668240850059033}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
