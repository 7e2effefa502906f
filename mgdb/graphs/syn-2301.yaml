id: syn-2301
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.1882872932781461, volume: 0.15825250133659205, height: 0.739867659222498}
- {id: 1, label: LEG_B, length: 0.18523094258510234, volume: 0.1771175437256549, height: 0.45945945945945943}
- {id: 2, label: LOWARM_A, length: 0.023581412988507338, volume: 0.028870388757351255,
  height: 0.5743589743589743}
- {id: 3, label: BODY, length: 0.07068230311399892, volume: 0.12120980676697471, height: 0.6675213675213676}
- {id: 4, label: HEAD, length: 0.08928597857037553, volume: 0.12777820209272128, height: 0.8903133903133903}
- {id: 5, label: UNLABELED, length: 0.010238430535965232, volume: 0.002902314213701978,
  height: 0.5683760683760684}
- {id: 6, label: ARM_A, length: 0.20452325756466497, volume: 0.1658901703200183, height: 0.7266214177978885}
- {id: 7, label: LEG_A, length: 0.2281703813632395, volume: 0.2179790727869854, height: 0.27004909983633385}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
