id: syn-1390
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17378007715633584, volume: 0.101023527847933, height: 0.8509418509418509}
- {id: 1, label: LEG_B, length: 0.23462295897944602, volume: 0.2257078293234082, height: 0.27634611355541583}
- {id: 2, label: BODY, length: 0.09175116309744917, volume: 0.2247773494616509, height: 0.6826826826826827}
- {id: 3, label: HEAD, length: 0.07116960620061343, volume: 0.11072710354911604, height: 0.9111969111969112}
- {id: 4, label: LEG_A, length: 0.2548961174098198, volume: 0.23993087863884088, height: 0.2608778991757714}
- {id: 5, label: ARM_A, length: 0.1737800771563358, volume: 0.0978333111790509, height: 0.8509418509418509}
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
