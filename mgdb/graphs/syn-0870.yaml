id: syn-0870
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1779009935211896, volume: 0.10801364023870416, height: 0.5395833333333333}
- {id: 1, label: HEAD, length: 0.10768227275047865, volume: 0.12710997442455244, height: 0.7504873294346976}
- {id: 2, label: BODY, length: 0.08571366253805039, volume: 0.20971867007672632, height: 0.5444444444444444}
- {id: 3, label: UNLABELED, length: 0.012094071587734928, volume: 0.00392156862745098,
  height: 0.6444444444444444}
- {id: 4, label: LEG_B, length: 0.21720828465678868, volume: 0.23827791986359761,
  height: 0.23468834688346885}
- {id: 5, label: LOWARM_A, length: 0.10195972776089983, volume: 0.018840579710144925,
  height: 0.9236625514403292}
- {id: 6, label: ARM_A, length: 0.08794265746161692, volume: 0.08192668371696504,
  height: 0.7391203703703703}
- {id: 7, label: LEG_A, length: 0.209498329723241, volume: 0.21219096334185847, height: 0.22777777777777775}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 7]
- [3, 6]
- [4, 7]
- [5, 6]
