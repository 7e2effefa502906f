id: syn-3900
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1860
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1860
nodes:
- {id: 0, label: ARM_B, length: 0.17000260272815504, volume: 0.08972621306587152,
  height: 0.8270769817073171}
- {id: 1, label: HEAD, length: 0.11780991614357574, volume: 0.12523719165085387, height: 0.8168312040263258}
- {id: 2, label: ARM_A, length: 0.15669700903193, volume: 0.0920303605313093, height: 0.7925014518002323}
- {id: 3, label: BODY, length: 0.07984460744876559, volume: 0.20235836269991866, height: 0.580221036585366}
- {id: 4, label: UNLABELED, length: 0.0332029351959731, volume: 0.0032529140688533475,
  height: 0.9762872628726288}
- {id: 5, label: LEG_B, length: 0.2061699298039358, volume: 0.24207102195716995, height: 0.25609756097560976}
- {id: 6, label: LEG_A, length: 0.23627299964766474, volume: 0.2453239360260233, height: 0.2478729438457175}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
