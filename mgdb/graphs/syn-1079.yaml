id: syn-1079
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_r+a_pose+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_r
  left_arm_pose: a_pose
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17357920500080967, volume: 0.10900307422046554,
  height: 0.8688683827100536}
- {id: 1, label: LEG_B, length: 0.23847568860865082, volume: 0.2377689942907335, height: 0.2622401073105297}
- {id: 2, label: LOWBODY, length: 0.07734505226474268, volume: 0.19815546772068515,
  height: 0.6549295774647887}
- {id: 3, label: BODY, length: 0.018892421962246317, volume: 0.014756258234519107,
  height: 0.7746478873239436}
- {id: 4, label: HEAD, length: 0.08300713507323515, volume: 0.12867808519982435, height: 0.8943661971830986}
- {id: 5, label: LEG_A, length: 0.23401570165019406, volume: 0.21800614844093108,
  height: 0.2746478873239437}
- {id: 6, label: ARM_A, length: 0.17468479544012147, volume: 0.09363197189284148,
  height: 0.7303822937625755}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
