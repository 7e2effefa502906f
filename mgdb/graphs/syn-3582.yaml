id: syn-3582
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat+walk_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
  left_arm_pose: walk_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10322876113398466, volume: 0.10075581064954252,
  height: 0.6334635416666666}
- {id: 1, label: LEG_B, length: 0.24544481368541773, volume: 0.2622606126044212, height: 0.24231770833333333}
- {id: 2, label: LOWBODY, length: 0.059460501623455356, volume: 0.09092458941865089,
  height: 0.5859375}
- {id: 3, label: BODY, length: 0.024866588406968603, volume: 0.032732852190714326,
  height: 0.7109374999999999}
- {id: 4, label: LEG_A, length: 0.2660294400889814, volume: 0.2724328010456327, height: 0.24900793650793643}
- {id: 5, label: HEAD_UPARM, length: 0.09529297800266245, volume: 0.14286526112405523,
  height: 0.8743872549019607}
- {id: 6, label: ARM_A, length: 0.2056769170585299, volume: 0.09802807296698299, height: 0.5844381313131312}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
