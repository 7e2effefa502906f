id: syn-2763
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_l+rest+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_l
  left_arm_pose: rest
  right_arm_pose: a_pose
nodes:
- {id: 0, label: LEG_B, length: 0.25044840889267744, volume: 0.2510182207931404, height: 0.29638028050726467}
- {id: 1, label: ARM_B, length: 0.15808874362488962, volume: 0.11050375133976421,
  height: 0.7713920817369093}
- {id: 2, label: BODY, length: 0.07146309807712536, volume: 0.17266881028938907, height: 0.6916323731138546}
- {id: 3, label: LEG_A, length: 0.2566167832659211, volume: 0.2610932475884244, height: 0.2816555872111427}
- {id: 4, label: HEAD, length: 0.07752470638909313, volume: 0.11414790996784566, height: 0.9005083514887436}
- {id: 5, label: ARM_A, length: 0.1638995695378578, volume: 0.08960342979635584, height: 0.7661941777168115}
- {id: 6, label: UNLABELED, length: 0.021958690212435336, volume: 0.0009646302250803859,
  height: 0.6306584362139918}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
