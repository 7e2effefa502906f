id: syn-0858
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.07939587433504093, volume: 0.0137350845566143,
  height: 0.5684931506849314}
- {id: 1, label: ARM_B, length: 0.08471168937557925, volume: 0.10756288093398572,
  height: 0.7397260273972602}
- {id: 2, label: LOWBODY, length: 0.05518013886518224, volume: 0.06137865911237015,
  height: 0.6232876712328766}
- {id: 3, label: LEG_B, length: 0.19963895692739883, volume: 0.20259249721006092,
  height: 0.2606080855329101}
- {id: 4, label: LOWBODY, length: 0.026044693348789928, volume: 0.0503905914670787,
  height: 0.5684931506849314}
- {id: 5, label: LOWBODY, length: 0.047538787744303944, volume: 0.09915014164305946,
  height: 0.6712328767123288}
- {id: 6, label: LEG_A, length: 0.20757883375268354, volume: 0.21684264743754825,
  height: 0.2488053520229372}
- {id: 7, label: BODY, length: 0.029560542596073897, volume: 0.050562280024036385,
  height: 0.7747336377473363}
- {id: 8, label: HEAD, length: 0.07897077725535936, volume: 0.12112627693364234, height: 0.9215182648401825}
- {id: 9, label: ARM_A, length: 0.1417460474443519, volume: 0.07459867799811142, height: 0.8260189413157449}
- {id: 10, label: UNLABELED, length: 0.024462080873101328, volume: 0.0011159756202249117,
  height: 0.8047945205479451}
- {id: 11, label: UNLABELED, length: 0.025171577482134753, volume: 0.000944287063267233,
  height: 0.803082191780822}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 7]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
- [9, 10]
- [9, 11]
- [10, 11]
