id: syn-2151
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16494384441177087, volume: 0.10184512567194538,
  height: 0.7032258064516129}
- {id: 1, label: HEAD_UPARM, length: 0.09255707298702497, volume: 0.14143542060148193,
  height: 0.916862745098039}
- {id: 2, label: BODY_LEGS, length: 0.10879394381632844, volume: 0.2788754903385152,
  height: 0.6602222222222222}
- {id: 3, label: ARM_A, length: 0.15217979521882716, volume: 0.09835827400842656,
  height: 0.7930666666666667}
- {id: 4, label: LEG_B, length: 0.2439657544303396, volume: 0.18988813017579545, height: 0.2320987654320987}
- {id: 5, label: LEG_A, length: 0.2375595891357091, volume: 0.18959755920383556, height: 0.23707070707070702}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
