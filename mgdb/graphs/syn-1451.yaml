id: syn-1451
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1778709339249529, volume: 0.11025676232321845, height: 0.6133583021223472}
- {id: 1, label: LOWBODY, length: 0.07378514369037778, volume: 0.16819991761636688,
  height: 0.5791867308721241}
- {id: 2, label: HEAD, length: 0.0871798372367263, volume: 0.11094329259920362, height: 0.7808988764044943}
- {id: 3, label: BODY, length: 0.018861583305513113, volume: 0.027598517094603873,
  height: 0.6788389513108614}
- {id: 4, label: LEG_B, length: 0.2562176899382064, volume: 0.26129342303995606, height: 0.2280237937871778}
- {id: 5, label: ARM_A, length: 0.1745785127305614, volume: 0.07606755457915694, height: 0.8576779026217227}
- {id: 6, label: LEG_A, length: 0.21150629917366212, volume: 0.24564053274749414,
  height: 0.4107974787613045}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
