id: syn-4460
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_B, length: 0.17634602260850982, volume: 0.10047726701833712,
  height: 0.6138392857142857}
- {id: 1, label: BODY, length: 0.024582596959030426, volume: 0.01268525496106506,
  height: 0.7890625}
- {id: 2, label: BODY_LEGS, length: 0.1522662131281721, volume: 0.3461441848781714,
  height: 0.608016304347826}
- {id: 3, label: LEG_B, length: 0.20278164514347558, volume: 0.17068575734740016,
  height: 0.21197916666666655}
- {id: 4, label: HEAD, length: 0.07876981599042715, volume: 0.11077618688771668, height: 0.9062499999999999}
- {id: 5, label: ARM_A, length: 0.15952019109307786, volume: 0.09959809093192666,
  height: 0.6454326923076924}
- {id: 6, label: LEG_A, length: 0.20573351507730706, volume: 0.15963325797538308,
  height: 0.21118951612903217}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
