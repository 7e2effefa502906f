id: syn-0282
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_r+walk_r+rest
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_r
  left_arm_pose: walk_r
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.19013318909397178, volume: 0.09748573191423723,
  height: 0.730654761904762}
- {id: 1, label: BODY, length: 0.08961401590565024, volume: 0.2164121548665741, height: 0.6467013888888888}
- {id: 2, label: HEAD, length: 0.08893687991195055, volume: 0.11676692889094555, height: 0.8880718954248364}
- {id: 3, label: LEG_B, length: 0.2555100207091089, volume: 0.25235230603115844, height: 0.25966183574879215}
- {id: 4, label: ARM_A, length: 0.14142787923204536, volume: 0.10427271325003856,
  height: 0.715909090909091}
- {id: 5, label: LEG_A, length: 0.23437801514727327, volume: 0.21271016504704612,
  height: 0.27083333333333337}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
