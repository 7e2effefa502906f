id: syn-3812
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1860
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1860
nodes:
- {id: 0, label: ARM_A, length: 0.11255445412983316, volume: 0.06878980891719745,
  height: 0.689873417721519}
- {id: 1, label: HEAD_UPARM, length: 0.10725294933052155, volume: 0.17464968152866242,
  height: 0.8924050632911393}
- {id: 2, label: UNLABELED, length: 0.01611225356154984, volume: 0.0071337579617834395,
  height: 0.7749648382559773}
- {id: 3, label: LEG_A, length: 0.2340233887348099, volume: 0.13070063694267517, height: 0.1807503706237883}
- {id: 4, label: BODY_LEGS, length: 0.17182293835684498, volume: 0.3778343949044586,
  height: 0.5886075949367088}
- {id: 5, label: ARM_B, length: 0.13127343894094134, volume: 0.11184713375796179,
  height: 0.6994842944210031}
- {id: 6, label: LEG_B, length: 0.2269605769454992, volume: 0.12904458598726115, height: 0.176993115700644}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
