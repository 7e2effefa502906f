id: syn-1298
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: LEG_B, length: 0.2310826868212641, volume: 0.2369300708650889, height: 0.3943376068376068}
- {id: 1, label: ARM_B, length: 0.17639966360112858, volume: 0.10094932477603957,
  height: 0.7925407925407925}
- {id: 2, label: BODY, length: 0.0805872679489359, volume: 0.20189864955207915, height: 0.6797385620915033}
- {id: 3, label: LEG_A, length: 0.25419421569166906, volume: 0.2560502741008156, height: 0.25393162393162394}
- {id: 4, label: HEAD, length: 0.0813365023358737, volume: 0.10750100280786201, height: 0.9030448717948717}
- {id: 5, label: ARM_A, length: 0.1763996636011286, volume: 0.09667067789811472, height: 0.7925407925407925}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
