id: syn-1437
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18351360769782052, volume: 0.09939091915836101,
  height: 0.8609381486093814}
- {id: 1, label: LOWBODY, length: 0.07394049201439146, volume: 0.17621816168327797,
  height: 0.7054794520547945}
- {id: 2, label: BODY, length: 0.013472714910711493, volume: 0.01674972314507198,
  height: 0.8082191780821918}
- {id: 3, label: HEAD, length: 0.10787553527282866, volume: 0.11088039867109635, height: 0.9354207436399219}
- {id: 4, label: LEG_B, length: 0.2575333573616384, volume: 0.3068936877076412, height: 0.2842465753424657}
- {id: 5, label: ARM_A, length: 0.17045358876328925, volume: 0.0739202657807309, height: 0.8643393725143612}
- {id: 6, label: LEG_A, length: 0.19321070397932025, volume: 0.2159468438538206, height: 0.49531362653208366}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
