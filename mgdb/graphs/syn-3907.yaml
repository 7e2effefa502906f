id: syn-3907
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2100
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2100
nodes:
- {id: 0, label: LEG_B, length: 0.234876389257238, volume: 0.2492533260928591, height: 0.2327608305562675}
- {id: 1, label: LEG_A, length: 0.22174004497509156, volume: 0.23920716806950856,
  height: 0.24726177437020802}
- {id: 2, label: BODY, length: 0.09101582677528806, volume: 0.21965788759163726, height: 0.6091030789825971}
- {id: 3, label: ARM_A, length: 0.1747959266645429, volume: 0.07181645397773553, height: 0.8363107602825093}
- {id: 4, label: ARM_B, length: 0.19645135618428983, volume: 0.10467010589193591,
  height: 0.8313253012048193}
- {id: 5, label: HEAD, length: 0.0811204561435497, volume: 0.11539505837632366, height: 0.8245481927710844}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
