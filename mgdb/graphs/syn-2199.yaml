id: syn-2199
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: legs_together
nodes:
- {id: 0, label: UNLABELED, length: 0.02965396082708761, volume: 0.0017954664472207677,
  height: 0.6103896103896104}
- {id: 1, label: UNLABELED, length: 0.034149877491093696, volume: 0.0023939552629610237,
  height: 0.6311688311688312}
- {id: 2, label: ARM_B, length: 0.18478258360177932, volume: 0.09246652203186953,
  height: 0.7516233766233766}
- {id: 3, label: BODY, length: 0.017074938745546855, volume: 0.015111842597441463,
  height: 0.7662337662337662}
- {id: 4, label: HEAD, length: 0.11196846112913508, volume: 0.1241864292661031, height: 0.8896103896103896}
- {id: 5, label: BODY_LEGS, length: 0.358956775871853, volume: 0.651230642627366,
  height: 0.35271078128220984}
- {id: 6, label: ARM_A, length: 0.2018575223473262, volume: 0.10914939777062918, height: 0.7522477522477521}
- {id: 7, label: UNLABELED, length: 0.031901919159090665, volume: 0.0021695219570584275,
  height: 0.6337662337662338}
- {id: 8, label: UNLABELED, length: 0.02965396082708762, volume: 0.00149622203935064,
  height: 0.6103896103896104}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
