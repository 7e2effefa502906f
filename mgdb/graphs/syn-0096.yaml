id: syn-0096
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 1
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1803830696147785, volume: 0.16781249999999998, height: 0.7696953781512605}
- {id: 1, label: LEG_B, length: 0.23383191220051083, volume: 0.210625, height: 0.2965686274509803}
- {id: 2, label: HEAD, length: 0.0672395818989956, volume: 0.10953125, height: 0.9496434937611411}
- {id: 3, label: BODY, length: 0.019008436922292163, volume: 0.022187500000000002,
  height: 0.8468137254901961}
- {id: 4, label: LOWBODY, length: 0.0741282697242174, volume: 0.15890625, height: 0.7274159663865547}
- {id: 5, label: LOWBODY, length: 0.016627401433653047, volume: 0.014687500000000001,
  height: 0.6184640522875818}
- {id: 6, label: ARM_A, length: 0.16840113651754532, volume: 0.12453125000000001,
  height: 0.7930283224400874}
- {id: 7, label: LEG_A, length: 0.240380191688007, volume: 0.19171875, height: 0.2953716370269038}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
