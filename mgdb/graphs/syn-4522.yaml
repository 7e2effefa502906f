id: syn-4522
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2175
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2175
nodes:
- {id: 0, label: BODY_LEGS, length: 0.13369476395008906, volume: 0.3373253493013972,
  height: 0.46497584541062803}
- {id: 1, label: ARM_B, length: 0.18703708637112879, volume: 0.11169328010645374,
  height: 0.7647342995169085}
- {id: 2, label: LEG_B, length: 0.18602135772066417, volume: 0.15868263473053892,
  height: 0.207290294246816}
- {id: 3, label: BODY, length: 0.029175748146128482, volume: 0.050316034597471714,
  height: 0.6594202898550726}
- {id: 4, label: LEG_A, length: 0.19878993279635687, volume: 0.15136393878908846,
  height: 0.20331262939958591}
- {id: 5, label: HEAD, length: 0.06599602196216746, volume: 0.1120259481037924, height: 0.7753623188405796}
- {id: 6, label: ARM_A, length: 0.15741091166705048, volume: 0.0769294743845642, height: 0.7969082125603866}
- {id: 7, label: UNLABELED, length: 0.021733662053602852, volume: 0.00083166999334664,
  height: 0.9770531400966185}
- {id: 8, label: UNLABELED, length: 0.020140515332811783, volume: 0.00083166999334664,
  height: 0.9770531400966185}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
