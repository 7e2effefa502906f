id: syn-2021
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l+reach_side_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
  left_arm_pose: reach_side_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.19152585879825787, volume: 0.16491626454726085,
  height: 0.5599128540305012}
- {id: 1, label: LEG_B, length: 0.21734070971082214, volume: 0.18317721638754847,
  height: 0.20164609053497942}
- {id: 2, label: HEAD, length: 0.08017308599787513, volume: 0.11562115621156212, height: 0.7530864197530863}
- {id: 3, label: LOWBODY, length: 0.07960327048113171, volume: 0.17106632604787586,
  height: 0.5305898491083677}
- {id: 4, label: BODY, length: 0.01996829854682585, volume: 0.021950988740656634,
  height: 0.6419753086419754}
- {id: 5, label: LOWBODY, length: 0.020964457726799435, volume: 0.0236540826946731,
  height: 0.4218106995884774}
- {id: 6, label: ARM_A, length: 0.16177675527338906, volume: 0.07805847289242122,
  height: 0.8333333333333333}
- {id: 7, label: LEG_A, length: 0.22864756346489878, volume: 0.2415554924780017, height: 0.23270625122476973}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [5, 7]
