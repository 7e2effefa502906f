id: syn-3460
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.020214043288797175, volume: 0.0018807255960686772,
  height: 0.4852430555555555}
- {id: 1, label: UNLABELED, length: 0.024638720977913454, volume: 0.002366074136989626,
  height: 0.47986111111111107}
- {id: 2, label: ARM_B, length: 0.16173857732706692, volume: 0.10762603894922043,
  height: 0.6310185185185186}
- {id: 3, label: BODY, length: 0.07232198483063014, volume: 0.17508948613723233, height: 0.568359375}
- {id: 4, label: HEAD, length: 0.09605138795841157, volume: 0.12697931201844326, height: 0.7598684210526315}
- {id: 5, label: ARM_A, length: 0.1863257914212371, volume: 0.1121155129527392, height: 0.8469328703703702}
- {id: 6, label: LEG_B, length: 0.2146787278673886, volume: 0.23163259115452287, height: 0.34399224806201545}
- {id: 7, label: LEG_A, length: 0.224030766328555, volume: 0.24231025905478376, height: 0.23039215686274508}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [6, 7]
