id: syn-4407
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2100
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2100
nodes:
- {id: 0, label: LEG_A, length: 0.23828385416755785, volume: 0.23145280732462636,
  height: 0.25559947299077723}
- {id: 1, label: LEG_B, length: 0.24893478313145095, volume: 0.25313046990709576,
  height: 0.2623192410426452}
- {id: 2, label: LOWBODY, length: 0.08265890872004203, volume: 0.2004847179210987,
  height: 0.6493506493506493}
- {id: 3, label: ARM_A, length: 0.17541324435140043, volume: 0.08307526592163728,
  height: 0.887291280148423}
- {id: 4, label: ARM_B, length: 0.15621922815989886, volume: 0.10286791436650061,
  height: 0.6726606726606725}
- {id: 5, label: BODY, length: 0.015895690829699487, volume: 0.016965127238454288,
  height: 0.7647907647907647}
- {id: 6, label: HEAD, length: 0.0825942906399504, volume: 0.11202369732058705, height: 0.8766233766233766}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
