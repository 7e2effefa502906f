id: syn-2459
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+t_pose+reach_side_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: t_pose
  left_arm_pose: reach_side_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.14417817894177112, volume: 0.09444275736410568,
  height: 0.6709876543209877}
- {id: 1, label: HEAD, length: 0.08266014769345538, volume: 0.12549347099908895, height: 0.7607638888888888}
- {id: 2, label: BODY, length: 0.09296997651194984, volume: 0.20080473732159126, height: 0.5781045751633987}
- {id: 3, label: ARM_A, length: 0.19445210696433254, volume: 0.10507136349832978,
  height: 0.8480902777777777}
- {id: 4, label: LEG_B, length: 0.24286979494424565, volume: 0.23921955663528696,
  height: 0.22962962962962966}
- {id: 5, label: LEG_A, length: 0.24286979494424563, volume: 0.2349681141815973, height: 0.22962962962962966}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
