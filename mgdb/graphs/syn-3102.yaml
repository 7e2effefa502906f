id: syn-3102
topology: ARM*2+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.21322291114025205, volume: 0.11026150787582198,
  height: 0.7195945945945945}
- {id: 1, label: LEG_B, length: 0.31126476484008053, volume: 0.2603609114543508, height: 0.25955955955955956}
- {id: 2, label: ARM_A, length: 0.10375498178238737, volume: 0.2306163021868787, height: 0.661688003793267}
- {id: 3, label: HEAD_UPARM, length: 0.09334302374850977, volume: 0.1665392261813733,
  height: 0.891891891891892}
- {id: 4, label: LEG_A, length: 0.27841431848877024, volume: 0.23222205230157517,
  height: 0.2703681942812379}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
