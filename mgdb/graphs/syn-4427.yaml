id: syn-4427
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2700
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2700
nodes:
- {id: 0, label: ARM_A, length: 0.10145595830966306, volume: 0.09753246753246753,
  height: 0.6527977044476327}
- {id: 1, label: LOWBODY, length: 0.06337655981364423, volume: 0.15428571428571428,
  height: 0.5969355847404628}
- {id: 2, label: BODY, length: 0.03987672501376866, volume: 0.06896103896103896, height: 0.7084785133565622}
- {id: 3, label: HEAD_UPARM, length: 0.07569955971710496, volume: 0.14285714285714285,
  height: 0.8350754936120791}
- {id: 4, label: ARM_B, length: 0.18747374042933268, volume: 0.08103896103896104,
  height: 0.8446661739344666}
- {id: 5, label: LEG_A, length: 0.2657812800053763, volume: 0.23558441558441556, height: 0.24684310672893947}
- {id: 6, label: LEG_B, length: 0.2663361767111102, volume: 0.21974025974025974, height: 0.24001413927182744}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
