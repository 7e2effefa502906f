id: syn-4010
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 750
nodes:
- {id: 0, label: LEG_B, length: 0.21332762778993639, volume: 0.2040204769634162, height: 0.281203007518797}
- {id: 1, label: LEG_A, length: 0.21802545981649027, volume: 0.17592708203271323,
  height: 0.2877192982456141}
- {id: 2, label: LOWBODY, length: 0.10540526488067786, volume: 0.2746909726557623,
  height: 0.6955165692007798}
- {id: 3, label: ARM_B, length: 0.16875152816128025, volume: 0.0998876264202772, height: 0.6832358674463938}
- {id: 4, label: BODY, length: 0.02070076695388363, volume: 0.023348732675739794,
  height: 0.8128654970760234}
- {id: 5, label: HEAD, length: 0.09937325903312388, volume: 0.12635784742165065, height: 0.9150097465886943}
- {id: 6, label: ARM_A, length: 0.17441609336460762, volume: 0.09576726183044076,
  height: 0.6902750703920296}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
