id: syn-2605
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 2
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1826325869460093, volume: 0.11056979453505615, height: 0.7218954248366013}
- {id: 1, label: HEAD, length: 0.08536533109124936, volume: 0.11522982418979032, height: 0.8999999999999999}
- {id: 2, label: LEG_B, length: 0.2266823402402422, volume: 0.22632916754924806, height: 0.27850678733031675}
- {id: 3, label: LOWBODY, length: 0.0696607076277357, volume: 0.1840711713619996,
  height: 0.6705882352941176}
- {id: 4, label: BODY, length: 0.01425640757230397, volume: 0.026053802160559202,
  height: 0.7823529411764707}
- {id: 5, label: ARM_A, length: 0.14921237138099527, volume: 0.08705782673162467,
  height: 0.7683569979716025}
- {id: 6, label: LEG_A, length: 0.2391289284917218, volume: 0.24888794746875664, height: 0.2988687782805429}
- {id: 7, label: UNLABELED, length: 0.013897518657032195, volume: 0.0005295488244016099,
  height: 0.6058823529411765}
- {id: 8, label: UNLABELED, length: 0.019163807992710093, volume: 0.0012709171785638637,
  height: 0.6}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [5, 7]
- [5, 8]
- [7, 8]
