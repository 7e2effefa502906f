id: syn-2971
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.02213623993252128, volume: 0.0010188087774294673,
  height: 0.5640243902439024}
- {id: 1, label: UNLABELED, length: 0.018549699370973578, volume: 0.0006269592476489029,
  height: 0.5548780487804877}
- {id: 2, label: ARM_B, length: 0.16226313415423985, volume: 0.09506269592476489,
  height: 0.7279226240538268}
- {id: 3, label: BODY, length: 0.07815310605346269, volume: 0.17923197492163012, height: 0.6770833333333334}
- {id: 4, label: HEAD, length: 0.08204064520514906, volume: 0.12108150470219436, height: 0.8956639566395664}
- {id: 5, label: LEG_B, length: 0.2449778905678993, volume: 0.2954545454545455, height: 0.3032839151920931}
- {id: 6, label: ARM_A, length: 0.15269335091073066, volume: 0.10446708463949844,
  height: 0.757151460403493}
- {id: 7, label: LEG_A, length: 0.20054557739319573, volume: 0.20039184952978056,
  height: 0.45982227264133096}
- {id: 8, label: UNLABELED, length: 0.016189511886384202, volume: 0.0011755485893416929,
  height: 0.592479674796748}
- {id: 9, label: UNLABELED, length: 0.022450844525443693, volume: 0.0014890282131661446,
  height: 0.586178861788618}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 6]
- [5, 7]
- [6, 8]
- [6, 9]
- [8, 9]
