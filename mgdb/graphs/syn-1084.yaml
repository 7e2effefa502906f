id: syn-1084
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_l+rest+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_l
  left_arm_pose: rest
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.15437531797111562, volume: 0.10743061772605192,
  height: 0.8341995841995843}
- {id: 1, label: BODY, length: 0.07089078480334347, volume: 0.13974932855863922, height: 0.668918918918919}
- {id: 2, label: UNLABELED, length: 0.014894540596252072, volume: 0.005998209489704567,
  height: 0.7702702702702702}
- {id: 3, label: LEG_B, length: 0.2675164770434694, volume: 0.27708146821844226, height: 0.2846463484761356}
- {id: 4, label: HEAD, length: 0.09097561446779237, volume: 0.13312444046553268, height: 0.891891891891892}
- {id: 5, label: LEG_A, length: 0.21706650539968997, volume: 0.22775290957923008,
  height: 0.45056899004267437}
- {id: 6, label: ARM_A, length: 0.18428075971833702, volume: 0.1088630259623993, height: 0.7372372372372372}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
