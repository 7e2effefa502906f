id: syn-2643
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.24660375322111797, volume: 0.25099131925838597,
  height: 0.29638028050726467}
- {id: 1, label: ARM_B, length: 0.1780753939029529, volume: 0.10106097953059692, height: 0.8550174105729661}
- {id: 2, label: BODY, length: 0.07438828257937703, volume: 0.18175972564569712, height: 0.6977880658436214}
- {id: 3, label: HEAD, length: 0.06979897180169829, volume: 0.11049190869145857, height: 0.9066358024691359}
- {id: 4, label: LEG_A, length: 0.25305820459190087, volume: 0.2568856499839245, height: 0.2816555872111427}
- {id: 5, label: ARM_A, length: 0.17807539390295293, volume: 0.09881041688993676,
  height: 0.8550174105729661}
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
