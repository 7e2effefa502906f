id: syn-0638
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.23183881398503642, volume: 0.2331852464097531, height: 0.2476190476190477}
- {id: 1, label: ARM_B, length: 0.10417936626391228, volume: 0.08709577435685506,
  height: 0.643640350877193}
- {id: 2, label: BODY, length: 0.08611209252340904, volume: 0.13265833247236286, height: 0.5802968960863697}
- {id: 3, label: HEAD_UPARM, length: 0.10703777586586907, volume: 0.15786754830044428,
  height: 0.8586171310629516}
- {id: 4, label: LEG_A, length: 0.2567731185090861, volume: 0.28226056410786243, height: 0.26810616284300504}
- {id: 5, label: ARM_A, length: 0.2140588328526872, volume: 0.1069325343527224, height: 0.8032961190855927}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
