id: syn-4667
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 105
nodes:
- {id: 0, label: LEG_A, length: 0.1291096449924271, volume: 0.07994719084641337, height: 0.10989583333333333}
- {id: 1, label: ARM_B, length: 0.19474804458644812, volume: 0.08808860202435088,
  height: 0.7393055555555557}
- {id: 2, label: BODY_LEGS, length: 0.22635313826355044, volume: 0.5284582660994572,
  height: 0.5125000000000001}
- {id: 3, label: LEG_B, length: 0.13363339511050742, volume: 0.06557136570338858,
  height: 0.12897727272727272}
- {id: 4, label: HEAD, length: 0.07075213808453963, volume: 0.11082587648525742, height: 0.9181547619047619}
- {id: 5, label: BODY, length: 0.025271051392727506, volume: 0.017749743288836727,
  height: 0.8008333333333333}
- {id: 6, label: ARM_A, length: 0.16584656745341197, volume: 0.10569165321989143,
  height: 0.7331666666666667}
- {id: 7, label: UNLABELED, length: 0.021600599372609528, volume: 0.0011001906997212848,
  height: 0.5697916666666668}
- {id: 8, label: UNLABELED, length: 0.03268542074377825, volume: 0.002567111632682998,
  height: 0.5569444444444446}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
