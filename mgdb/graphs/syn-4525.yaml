id: syn-4525
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 15
nodes:
- {id: 0, label: UNLABELED, length: 0.022225280376502808, volume: 0.0015000441189446747,
  height: 0.5289855072463768}
- {id: 1, label: UNLABELED, length: 0.0222252803765028, volume: 0.0008823788934968676,
  height: 0.5289855072463768}
- {id: 2, label: ARM_B, length: 0.1594610273339765, volume: 0.1058854672196241, height: 0.6937618147448018}
- {id: 3, label: BODY_LEGS, length: 0.1316545163571472, volume: 0.2949792640960028,
  height: 0.6166666666666666}
- {id: 4, label: HEAD, length: 0.10300681651062923, volume: 0.15009264978381714, height: 0.8903985507246378}
- {id: 5, label: LEG_B, length: 0.21179663517941405, volume: 0.18150533839230562,
  height: 0.2708074534161491}
- {id: 6, label: ARM_A, length: 0.13414285275496243, volume: 0.10165004853083914,
  height: 0.6804347826086956}
- {id: 7, label: LEG_A, length: 0.215487591110865, volume: 0.16350480896496955, height: 0.21974148061104584}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 6]
- [5, 7]
