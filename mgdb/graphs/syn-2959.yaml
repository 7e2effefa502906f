id: syn-2959
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19694209740708596, volume: 0.11476774095929795,
  height: 0.745925925925926}
- {id: 1, label: LOWBODY, length: 0.0862943114725999, volume: 0.1821758208503556,
  height: 0.6282407407407408}
- {id: 2, label: LEG_B, length: 0.2562852400890232, volume: 0.247843849296414, height: 0.2904139433551198}
- {id: 3, label: BODY, length: 0.054017553829556024, volume: 0.08828869723104858,
  height: 0.7718518518518517}
- {id: 4, label: LEG_A, length: 0.25042504753003964, volume: 0.22068391587229538,
  height: 0.2722222222222222}
- {id: 5, label: HEAD_UPARM, length: 0.12713414931524555, volume: 0.10863973369647452,
  height: 0.9247474747474747}
- {id: 6, label: ARM_A, length: 0.02890160035644962, volume: 0.03760024209411409,
  height: 0.8259259259259258}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
