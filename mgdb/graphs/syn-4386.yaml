id: syn-4386
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1200
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1200
nodes:
- {id: 0, label: ARM_A, length: 0.16682850486110481, volume: 0.09521938441388346,
  height: 0.806283460129614}
- {id: 1, label: BODY_LEGS, length: 0.14797381660492273, volume: 0.36201702685003284,
  height: 0.5442378134685828}
- {id: 2, label: HEAD, length: 0.07824583474959777, volume: 0.11394891944990179, height: 0.7857142857142855}
- {id: 3, label: BODY, length: 0.0178846794847692, volume: 0.023575638506876235, height: 0.7020757020757021}
- {id: 4, label: LEG_A, length: 0.21046343095288952, volume: 0.16240995415848072,
  height: 0.20908820908820905}
- {id: 5, label: ARM_B, length: 0.17754123578426964, volume: 0.08356254092992799,
  height: 0.8555729984301412}
- {id: 6, label: LEG_B, length: 0.2010624975624463, volume: 0.15926653569089724, height: 0.19340659340659339}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
