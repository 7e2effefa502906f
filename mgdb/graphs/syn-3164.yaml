id: syn-3164
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l+walk_l+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
  left_arm_pose: walk_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.19849778492135453, volume: 0.10305343511450381,
  height: 0.8456394538868764}
- {id: 1, label: LEG_B, length: 0.26425290163487813, volume: 0.2640458015267175, height: 0.23444062619320344}
- {id: 2, label: BODY, length: 0.07561480738786545, volume: 0.17297709923664117, height: 0.5882352941176472}
- {id: 3, label: HEAD, length: 0.08112278705852209, volume: 0.1197709923664122, height: 0.7725894481503942}
- {id: 4, label: LEG_A, length: 0.22532279161391439, volume: 0.2345801526717557, height: 0.40026893769610034}
- {id: 5, label: ARM_A, length: 0.15518892738346549, volume: 0.10557251908396946,
  height: 0.6093138997511552}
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
