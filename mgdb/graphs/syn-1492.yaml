id: syn-1492
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.2145289361062635, volume: 0.1943453560576034, height: 0.38545883940620784}
- {id: 1, label: ARM_B, length: 0.1880203533963413, volume: 0.15048223014929318, height: 0.7204739704739705}
- {id: 2, label: BODY, length: 0.08228334730437281, volume: 0.18760734575241117, height: 0.6791101055806938}
- {id: 3, label: LOWBODY, length: 0.018006005397497672, volume: 0.016646848989298454,
  height: 0.5491452991452991}
- {id: 4, label: HEAD, length: 0.07788778280264914, volume: 0.10490157220240455, height: 0.9030448717948717}
- {id: 5, label: ARM_A, length: 0.19107138013050157, volume: 0.15167129079138592,
  height: 0.7145550527903469}
- {id: 6, label: LEG_A, length: 0.2282021948623741, volume: 0.1943453560576034, height: 0.2411858974358974}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
