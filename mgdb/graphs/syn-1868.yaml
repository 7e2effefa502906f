id: syn-1868
topology: ARM*2+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.22740190874349922, volume: 0.09341806627326373,
  height: 0.6559198542805099}
- {id: 1, label: LEG_B, length: 0.293537979658562, volume: 0.2725374489332728, height: 0.25243236038917766}
- {id: 2, label: HEAD_UPARM, length: 0.1008613626402772, volume: 0.14516568315932818,
  height: 0.8763661202185794}
- {id: 3, label: ARM_A, length: 0.09358399841062459, volume: 0.2335905583295506, height: 0.6144125683060109}
- {id: 4, label: LEG_A, length: 0.28461475054703694, volume: 0.2552882433045846, height: 0.24163667866186864}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
