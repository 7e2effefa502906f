id: syn-4633
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1905
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1905
nodes:
- {id: 0, label: ARM_B, length: 0.1846698037436431, volume: 0.11056105610561055, height: 0.8004442798963347}
- {id: 1, label: HEAD, length: 0.06752741644759817, volume: 0.12720619888075763, height: 0.784409654272668}
- {id: 2, label: UNLABELED, length: 0.017520857811090453, volume: 0.007676854641985936,
  height: 0.7016742770167428}
- {id: 3, label: LOWBODY, length: 0.06168337088440563, volume: 0.1486583440952791,
  height: 0.6027397260273972}
- {id: 4, label: LEG_B, length: 0.22405759211801307, volume: 0.24939015640694503,
  height: 0.27631139325091886}
- {id: 5, label: LEG_A, length: 0.23175289496752238, volume: 0.2481704692208351, height: 0.26587795765877964}
- {id: 6, label: BODY, length: 0.05183401643488945, volume: 0.03558616731238341, height: 0.7009132420091323}
- {id: 7, label: ARM_A, length: 0.16095404759283777, volume: 0.07275075333620318,
  height: 0.8213286198261893}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [6, 7]
