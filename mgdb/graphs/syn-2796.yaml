id: syn-2796
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_r+walk_l+rest
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_r
  left_arm_pose: walk_l
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.02126851158064803, volume: 0.0009561245086582387,
  height: 0.6306584362139918}
- {id: 1, label: ARM_B, length: 0.16104457384248258, volume: 0.10559864017847657,
  height: 0.7678203997648443}
- {id: 2, label: LEG_B, length: 0.24855111911861993, volume: 0.2616594072028046, height: 0.2816555872111427}
- {id: 3, label: HEAD, length: 0.07006494270627851, volume: 0.10921066610007438, height: 0.9064429012345678}
- {id: 4, label: BODY, length: 0.07430502716096644, volume: 0.1872941676404972, height: 0.6975951646090536}
- {id: 5, label: LEG_A, length: 0.24257662152691895, volume: 0.2505046212684585, height: 0.29638028050726467}
- {id: 6, label: ARM_A, length: 0.1821892040640855, volume: 0.08477637310103049, height: 0.699502743484225}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
