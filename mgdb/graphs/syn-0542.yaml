id: syn-0542
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.13687781324040166, volume: 0.1055947854426942, height: 0.711916461916462}
- {id: 1, label: LEG_B, length: 0.26398421344457884, volume: 0.22357414448669202,
  height: 0.2662553858206031}
- {id: 2, label: BODY, length: 0.08283888938660383, volume: 0.19782726778924498, height: 0.675975975975976}
- {id: 3, label: HEAD, length: 0.08696450499897453, volume: 0.1276480173818577, height: 0.897804054054054}
- {id: 4, label: LEG_A, length: 0.2717403169026132, volume: 0.24627919608908203, height: 0.2720912401763464}
- {id: 5, label: ARM_A, length: 0.157594262026828, volume: 0.09907658881042912, height: 0.7104989604989606}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
