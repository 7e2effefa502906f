id: syn-4535
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 195
nodes:
- {id: 0, label: UNLABELED, length: 0.016999721096185975, volume: 0.0005155968032998196,
  height: 0.8568548387096773}
- {id: 1, label: ARM_A, length: 0.16743493901317982, volume: 0.0774254532955229, height: 0.8652927120669054}
- {id: 2, label: UNLABELED, length: 0.034875557177323775, volume: 0.0011171264071496091,
  height: 0.8806451612903227}
- {id: 3, label: BODY, length: 0.029753419452564264, volume: 0.03411532181833806,
  height: 0.8376344086021503}
- {id: 4, label: HEAD, length: 0.06165111651118185, volume: 0.10561141187591305, height: 0.9354838709677417}
- {id: 5, label: LEG_A, length: 0.1730551281624915, volume: 0.128641402423305, height: 0.22580645161290325}
- {id: 6, label: ARM_B, length: 0.195112254780557, volume: 0.11712640714960902, height: 0.6901433691756272}
- {id: 7, label: LEG_B, length: 0.17338875879024546, volume: 0.131477184841454, height: 0.2032258064516128}
- {id: 8, label: BODY_LEGS, length: 0.1477291050162704, volume: 0.4039700953854087,
  height: 0.6133707339878445}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 6]
- [3, 8]
- [5, 7]
- [5, 8]
- [6, 8]
- [7, 8]
