id: syn-3500
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c4
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
nodes:
- {id: 0, label: LOWARM_A, length: 0.08182645328384792, volume: 0.07298567465035954,
  height: 0.5625}
- {id: 1, label: BODY, length: 0.08434873630338063, volume: 0.04790215729573637, height: 0.6613498263888888}
- {id: 2, label: ARM_B, length: 0.08288325817461324, volume: 0.06613442047449182,
  height: 0.7520424836601308}
- {id: 3, label: LEG_B, length: 0.16332275893530906, volume: 0.1966479814280052, height: 0.22656249999999994}
- {id: 4, label: LEG_A, length: 0.020622945215334292, volume: 0.017382934148689203,
  height: 0.4687499999999999}
- {id: 5, label: LOWBODY, length: 0.049938197778383486, volume: 0.08561236623067776,
  height: 0.5952190170940171}
- {id: 6, label: HEAD, length: 0.07521545275526827, volume: 0.12105769775210916, height: 0.8587353801169589}
- {id: 7, label: LOWARM_A, length: 0.0266014947264556, volume: 0.0354453315214314,
  height: 0.46354166666666663}
- {id: 8, label: LOWBODY, length: 0.08434873630338063, volume: 0.04722269407168337,
  height: 0.6613498263888888}
- {id: 9, label: ARM_A, length: 0.08288325817461323, volume: 0.06364305531963083,
  height: 0.7520424836601307}
- {id: 10, label: LEG_A, length: 0.1672793393419493, volume: 0.1895702395107865, height: 0.22656249999999994}
- {id: 11, label: LOWARM_B, length: 0.08072936900746429, volume: 0.05639544759639884,
  height: 0.5625}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [1, 6]
- [1, 8]
- [1, 9]
- [2, 5]
- [2, 6]
- [2, 8]
- [2, 9]
- [3, 4]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [5, 9]
- [6, 8]
- [6, 9]
- [7, 10]
- [7, 11]
- [8, 9]
- [8, 11]
- [9, 11]
- [10, 11]
