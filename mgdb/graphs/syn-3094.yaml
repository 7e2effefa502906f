id: syn-3094
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.11684328642797104, volume: 0.0959862983096284, height: 0.7241597970830691}
- {id: 1, label: LOWBODY, length: 0.047128881327470444, volume: 0.06016829250130314,
  height: 0.6626506024096385}
- {id: 2, label: BODY, length: 0.03234022274958549, volume: 0.015712264502196736,
  height: 0.7409638554216867}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.11203849318340046, volume: 0.22228013999553206,
  height: 0.8855421686746988}
- {id: 4, label: LEG_B, length: 0.330148095085444, volume: 0.30009680542110356, height: 0.2859294320137694}
- {id: 5, label: LEG_A, length: 0.25030830560051287, volume: 0.22615235683967533,
  height: 0.46328169822145726}
- {id: 6, label: ARM_A, length: 0.1111927156256156, volume: 0.0796038424305607, height: 0.7171845275840202}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 6]
- [4, 5]
