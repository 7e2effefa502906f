id: syn-1374
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 0
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.22555325733456133, volume: 0.19159424049811905,
  height: 0.30042270531400966}
- {id: 1, label: ARM_B, length: 0.17519532315810699, volume: 0.13879880658970034,
  height: 0.7569444444444445}
- {id: 2, label: UNLABELED, length: 0.012667863276081376, volume: 0.009339732779867686,
  height: 0.625}
- {id: 3, label: HEAD, length: 0.06460534181368899, volume: 0.10870411207679334, height: 0.9391025641025642}
- {id: 4, label: BODY, length: 0.07393769341098683, volume: 0.1809573226099364, height: 0.7361111111111112}
- {id: 5, label: UNLABELED, length: 0.012667863276081381, volume: 0.009210014269036192,
  height: 0.8472222222222222}
- {id: 6, label: LOWBODY, length: 0.012667863276081381, volume: 0.010507199377351147,
  height: 0.625}
- {id: 7, label: ARM_A, length: 0.200214595765691, volume: 0.16539110131015694, height: 0.8021771771771772}
- {id: 8, label: LEG_A, length: 0.22249019868872077, volume: 0.18549747048903878,
  height: 0.29921497584541057}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 7]
- [6, 7]
- [6, 8]
- [7, 8]
