id: syn-0886
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.21236421538832875, volume: 0.25273092720440443,
  height: 0.4671474358974359}
- {id: 1, label: LOWBODY, length: 0.09129581680407764, volume: 0.03915057240234204,
  height: 0.7838541666666665}
- {id: 2, label: ARM_B, length: 0.15494868714555177, volume: 0.10757668443589967,
  height: 0.8541666666666666}
- {id: 3, label: LOWBODY, length: 0.07705434291682656, volume: 0.13973608319496636,
  height: 0.7265624999999999}
- {id: 4, label: LEG_A, length: 0.21415451055227894, volume: 0.23883596958839468,
  height: 0.31249999999999994}
- {id: 5, label: BODY, length: 0.011906069508287043, volume: 0.012147164205190946,
  height: 0.8437499999999999}
- {id: 6, label: UNLABELED, length: 0.013711180691148878, volume: 0.009700253430044568,
  height: 0.8749999999999999}
- {id: 7, label: HEAD_UPARM, length: 0.0871553012422518, volume: 0.13790090011360656,
  height: 0.9511718749999998}
- {id: 8, label: ARM_A, length: 0.13740987575124872, volume: 0.06222144542515074,
  height: 0.8449519230769231}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
