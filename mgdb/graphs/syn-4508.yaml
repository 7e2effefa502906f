id: syn-4508
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c6
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4155
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4155
nodes:
- {id: 0, label: UNLABELED, length: 0.03512496081402646, volume: 0.0072173913043478265,
  height: 0.08950086058519795}
- {id: 1, label: LEG_A, length: 0.11883119893679239, volume: 0.05947826086956522,
  height: 0.027951807228915673}
- {id: 2, label: LEG_A, length: 0.07469811485777704, volume: 0.06086956521739131,
  height: 0.1807228915662651}
- {id: 3, label: LEG_B, length: 0.0842063178730904, volume: 0.06565217391304348, height: 0.16867469879518074}
- {id: 4, label: BODY_LEGS, length: 0.16311778318968403, volume: 0.46669565217391307,
  height: 0.47039586919105}
- {id: 5, label: ARM_B, length: 0.06534293033885774, volume: 0.08347826086956522,
  height: 0.7447973713033954}
- {id: 6, label: HEAD, length: 0.09994280172568466, volume: 0.12434782608695653, height: 0.8079687169731558}
- {id: 7, label: ARM_A, length: 0.16375577029643745, volume: 0.09634782608695654,
  height: 0.8348566680515165}
- {id: 8, label: UNLABELED, length: 0.02491592299920411, volume: 0.00391304347826087,
  height: 0.8196787148594377}
- {id: 9, label: UNLABELED, length: 0.0171858286099366, volume: 0.001391304347826087,
  height: 0.8199464524765729}
- {id: 10, label: ARM_A, length: 0.1007970037575163, volume: 0.02956521739130435,
  height: 0.8646163601775523}
- {id: 11, label: UNLABELED, length: 0.026040683300496557, volume: 0.000608695652173913,
  height: 0.9849397590361445}
- {id: 12, label: UNLABELED, length: 0.026040683300496546, volume: 0.00043478260869565224,
  height: 0.9849397590361445}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [5, 9]
- [5, 10]
- [6, 7]
- [6, 8]
- [6, 9]
- [8, 9]
- [8, 10]
- [9, 10]
- [10, 11]
- [10, 12]
- [11, 12]
