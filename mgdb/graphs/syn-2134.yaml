id: syn-2134
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17985722593727865, volume: 0.10940318406399498,
  height: 0.7013157894736842}
- {id: 1, label: BODY, length: 0.06101484924265429, volume: 0.13010744255352522, height: 0.672064777327935}
- {id: 2, label: LEG_B, length: 0.24796411689914108, volume: 0.28585993255430947,
  height: 0.29003359462486}
- {id: 3, label: HEAD, length: 0.09740082310939828, volume: 0.13771468904399656, height: 0.8874269005847952}
- {id: 4, label: LEG_A, length: 0.21613407079494062, volume: 0.21417928005646616,
  height: 0.4605263157894737}
- {id: 5, label: ARM_A, length: 0.16539311808458868, volume: 0.12077484118892637,
  height: 0.7444331983805669}
- {id: 6, label: UNLABELED, length: 0.01611789796599917, volume: 0.0010195278801662616,
  height: 0.5855263157894736}
- {id: 7, label: UNLABELED, length: 0.016117897965999186, volume: 0.0009411026586150106,
  height: 0.5855263157894736}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
