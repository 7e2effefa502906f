id: syn-0481
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.10016428930512003, volume: 0.06579242322349249,
  height: 0.8054794520547945}
- {id: 1, label: ARM_A, length: 0.04817396733443508, volume: 0.06893073301950235,
  height: 0.732876712328767}
- {id: 2, label: HEAD_UPARM, length: 0.11446552712622711, volume: 0.22125084061869538,
  height: 0.8904109589041096}
- {id: 3, label: BODY, length: 0.05187540005107809, volume: 0.08697601434655906, height: 0.6301369863013698}
- {id: 4, label: LEG_B, length: 0.2970660844049683, volume: 0.2334678323245909, height: 0.2692078618225134}
- {id: 5, label: LOWARM_A, length: 0.08601882342649732, volume: 0.06500784577449002,
  height: 0.7165437302423603}
- {id: 6, label: LEG_A, length: 0.302235908351674, volume: 0.25857431069266984, height: 0.31573671901102573}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
