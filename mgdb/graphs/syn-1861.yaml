id: syn-1861
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.10434902389366424, volume: 0.08935771214252226,
  height: 0.7116666666666666}
- {id: 1, label: LEG_B, length: 0.26864160510723173, volume: 0.23300515705578992,
  height: 0.3}
- {id: 2, label: BODY, length: 0.08215708870107195, volume: 0.12545710267229254, height: 0.6410256410256411}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.1176135204094118, volume: 0.2327238631036099,
  height: 0.8726666666666665}
- {id: 4, label: LEG_A, length: 0.3228897379949562, volume: 0.23497421472105015, height: 0.25730496453900703}
- {id: 5, label: ARM_A, length: 0.10434902389366424, volume: 0.0844819503047351, height: 0.7116666666666666}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
