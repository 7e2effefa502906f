id: syn-0911
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.17974065250667545, volume: 0.12157140329145284,
  height: 0.6899669622674317}
- {id: 1, label: BODY, length: 0.06295765159190897, volume: 0.1242258007432313, height: 0.6549295774647887}
- {id: 2, label: UNLABELED, length: 0.017497587014208657, volume: 0.0057511944788533,
  height: 0.7496087636932708}
- {id: 3, label: LEG_B, length: 0.2738336211860966, volume: 0.22995929923907277, height: 0.27592829705505756}
- {id: 4, label: HEAD_UPARM, length: 0.10699316359894545, volume: 0.18120686604140862,
  height: 0.8870477768572218}
- {id: 5, label: LOWARM_A, length: 0.07293205191074888, volume: 0.066625376039639,
  height: 0.7288732394366199}
- {id: 6, label: LEG_A, length: 0.286045272191416, volume: 0.27066006016634225, height: 0.29193341869398215}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 6]
