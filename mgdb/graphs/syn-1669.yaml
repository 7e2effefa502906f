id: syn-1669
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19793580752473935, volume: 0.09464524765729586,
  height: 0.9087837837837838}
- {id: 1, label: LEG_B, length: 0.2217301824168408, volume: 0.22945113788487284, height: 0.27624135763670643}
- {id: 2, label: BODY, length: 0.08127158919680938, volume: 0.2066934404283802, height: 0.6748807631160573}
- {id: 3, label: UNLABELED, length: 0.014919782604704824, volume: 0.007764390896921017,
  height: 0.7987987987987987}
- {id: 4, label: HEAD, length: 0.06674906150297515, volume: 0.11191432396251674, height: 0.9115186615186616}
- {id: 5, label: LEG_A, length: 0.23179512636756847, volume: 0.20522088353413656,
  height: 0.24804804804804795}
- {id: 6, label: ARM_A, length: 0.18559845038636189, volume: 0.14431057563587685,
  height: 0.7302757302757303}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 6]
