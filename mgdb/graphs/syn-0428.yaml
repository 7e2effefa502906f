id: syn-0428
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24964350342224942, volume: 0.23826755625918805,
  height: 0.32279411764705884}
- {id: 1, label: ARM_B, length: 0.16867941161102568, volume: 0.10856044328847675,
  height: 0.8173076923076923}
- {id: 2, label: LOWBODY, length: 0.08306881100321646, volume: 0.18681442949225374,
  height: 0.698529411764706}
- {id: 3, label: LEG_A, length: 0.256723638455706, volume: 0.24720117607146896, height: 0.28202614379084967}
- {id: 4, label: BODY, length: 0.01924054342335875, volume: 0.027818613592672167,
  height: 0.8161764705882353}
- {id: 5, label: HEAD, length: 0.0742095579699056, volume: 0.11534547099400655, height: 0.925339366515837}
- {id: 6, label: ARM_A, length: 0.14843453411453805, volume: 0.07599231030193372,
  height: 0.7909207161125321}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
