id: syn-1453
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1754402350843049, volume: 0.11032800216860938, height: 0.6133583021223472}
- {id: 1, label: LOWBODY, length: 0.0722197591225397, volume: 0.17714827866630525,
  height: 0.5786516853932584}
- {id: 2, label: HEAD, length: 0.08598847940988431, volume: 0.10951477365139604, height: 0.7808988764044943}
- {id: 3, label: BODY, length: 0.018603829957836642, volume: 0.027243155326646788,
  height: 0.6788389513108614}
- {id: 4, label: LEG_B, length: 0.22766007899335436, volume: 0.23949579831932774,
  height: 0.3455992509363296}
- {id: 5, label: ARM_A, length: 0.1721928065382542, volume: 0.07508809975603145, height: 0.8576779026217227}
- {id: 6, label: LEG_A, length: 0.24789481089382578, volume: 0.2611818921116834, height: 0.22708858824428646}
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
