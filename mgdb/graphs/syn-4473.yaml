id: syn-4473
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 735
nodes:
- {id: 0, label: ARM_B, length: 0.15685076152923494, volume: 0.10458035477892509,
  height: 0.7894345238095236}
- {id: 1, label: HEAD, length: 0.10209697221902342, volume: 0.1347630394492984, height: 0.8973214285714286}
- {id: 2, label: LEG_B, length: 0.2090010061422581, volume: 0.1442061600917836, height: 0.22708333333333333}
- {id: 3, label: BODY_LEGS, length: 0.1495747903183333, volume: 0.3607801606213044,
  height: 0.6101190476190476}
- {id: 4, label: ARM_A, length: 0.15751618171906706, volume: 0.11737710705145178,
  height: 0.7990056818181818}
- {id: 5, label: LEG_A, length: 0.2249602880720831, volume: 0.13829317800723678, height: 0.20643939393939392}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
