id: syn-1126
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_l+arm_raised_l+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_l
  left_arm_pose: arm_raised_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.18649148786052058, volume: 0.111864406779661, height: 0.6620318872821654}
- {id: 1, label: BODY, length: 0.07974957041047205, volume: 0.1645851917930419, height: 0.5758620689655173}
- {id: 2, label: LEG_B, length: 0.2568451377021043, volume: 0.2763603925066904, height: 0.24211298606016135}
- {id: 3, label: HEAD, length: 0.08380593332291074, volume: 0.12239072256913469, height: 0.7689655172413792}
- {id: 4, label: LEG_A, length: 0.20840763561953835, volume: 0.22042818911685993,
  height: 0.383847549909256}
- {id: 5, label: ARM_A, length: 0.184700235084454, volume: 0.10437109723461195, height: 0.8388822829964327}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
