id: syn-4101
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 360
nodes:
- {id: 0, label: LEG_B, length: 0.14844229090375818, volume: 0.08710304601425793,
  height: 0.13466536712150742}
- {id: 1, label: ARM_B, length: 0.20675273575756303, volume: 0.10434219053791316,
  height: 0.7803030303030303}
- {id: 2, label: LEG_A, length: 0.16454581714870312, volume: 0.0762151652624757, height: 0.15705128205128205}
- {id: 3, label: BODY, length: 0.09567561011560234, volume: 0.1882047958522359, height: 0.7105263157894737}
- {id: 4, label: BODY_LEGS, length: 0.12932560855589373, volume: 0.2886584575502268,
  height: 0.46014492753623176}
- {id: 5, label: ARM_A, length: 0.17093658469707218, volume: 0.1423201555411536, height: 0.7069377990430623}
- {id: 6, label: UNLABELED, length: 0.013146015797798113, volume: 0.006999351911860013,
  height: 0.8289473684210527}
- {id: 7, label: HEAD, length: 0.07117533702360945, volume: 0.10615683732987687, height: 0.9210526315789471}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 6]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
