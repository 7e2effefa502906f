id: syn-2616
topology: ARM_C+BODY+HEAD_BODY_UPARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_C, length: 0.1771476632623188, volume: 0.08741681790683607, height: 0.7378749649565461}
- {id: 1, label: LOWBODY, length: 0.027527914075132127, volume: 0.015930631175640253,
  height: 0.6971544715447154}
- {id: 2, label: LOWBODY, length: 0.02327254878802231, volume: 0.02520669489816496,
  height: 0.6951219512195121}
- {id: 3, label: LEG_B, length: 0.28634175088276836, volume: 0.23028836458963506,
  height: 0.2720509280564503}
- {id: 4, label: LOWBODY, length: 0.04452967609695025, volume: 0.08923169993950394,
  height: 0.6454381210478771}
- {id: 5, label: BODY, length: 0.01857030587013656, volume: 0.01724137931034483, height: 0.7154471544715447}
- {id: 6, label: HEAD_BODY_UPARMS, length: 0.12654028947127655, volume: 0.3077233313167978,
  height: 0.8717664449371768}
- {id: 7, label: LEG_A, length: 0.2960698515533951, volume: 0.22696108086307729, height: 0.282241351825283}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
