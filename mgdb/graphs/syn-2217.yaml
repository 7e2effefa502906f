id: syn-2217
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.20745266896602854, volume: 0.10849784083898828,
  height: 0.8294573643410853}
- {id: 1, label: LEG_B, length: 0.2461109469484144, volume: 0.25547501542257867, height: 0.2507267441860465}
- {id: 2, label: BODY, length: 0.07184333167710055, volume: 0.1561536088834053, height: 0.6054263565891473}
- {id: 3, label: HEAD, length: 0.09075259138345115, volume: 0.13101480567550894, height: 0.8074935400516796}
- {id: 4, label: LEG_A, length: 0.21245735577049288, volume: 0.23665946946329428,
  height: 0.42470930232558135}
- {id: 5, label: ARM_A, length: 0.1713831052545125, volume: 0.11219925971622456, height: 0.6716118684843624}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
