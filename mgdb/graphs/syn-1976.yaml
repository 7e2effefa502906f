id: syn-1976
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat+knee_raised_r+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
  left_arm_pose: knee_raised_r
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.22944214461107396, volume: 0.2490390631983552, height: 0.247438524590164}
- {id: 1, label: ARM_B, length: 0.10478687017481966, volume: 0.09269688030749977,
  height: 0.6333045729076792}
- {id: 2, label: LOWBODY, length: 0.09469653572102357, volume: 0.06024850272637883,
  height: 0.5207194899817851}
- {id: 3, label: BODY, length: 0.05957895447120979, volume: 0.08930008045052291, height: 0.5966530054644809}
- {id: 4, label: UNLABELED, length: 0.012177603673447333, volume: 0.005810315544828818,
  height: 0.7049180327868853}
- {id: 5, label: HEAD_UPARM, length: 0.09239447682929883, volume: 0.15938142486815052,
  height: 0.8606557377049181}
- {id: 6, label: LEG_A, length: 0.22946808804610863, volume: 0.25422365245374096,
  height: 0.24697501951600317}
- {id: 7, label: ARM_A, length: 0.17745532647301818, volume: 0.08930008045052291,
  height: 0.7651880424300869}
edges:
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
