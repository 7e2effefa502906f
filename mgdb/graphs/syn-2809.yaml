id: syn-2809
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_r+walk_r+rest
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_r
  left_arm_pose: walk_r
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.0216383970742922, volume: 0.0009545020680878144,
  height: 0.6306584362139918}
- {id: 1, label: ARM_B, length: 0.161153297887867, volume: 0.0936472584579489, height: 0.7664228014022252}
- {id: 2, label: LEG_B, length: 0.2538572912767406, volume: 0.2675787464206173, height: 0.2816555872111427}
- {id: 3, label: HEAD, length: 0.07437193490980942, volume: 0.11496447131191008, height: 0.9062500000000001}
- {id: 4, label: BODY, length: 0.07629257754330578, volume: 0.1740375437480115, height: 0.6920438957475997}
- {id: 5, label: ARM_A, length: 0.16687473835914698, volume: 0.10785873369392301,
  height: 0.7211934156378601}
- {id: 6, label: LEG_A, length: 0.24581176294883808, volume: 0.2409587442995016, height: 0.29638028050726467}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
