id: syn-4491
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1095
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1095
nodes:
- {id: 0, label: BODY_LEGS, length: 0.38945799639695916, volume: 0.6469337114498405,
  height: 0.44698183760683774}
- {id: 1, label: ARM_B, length: 0.2728860489885784, volume: 0.1261077632045374, height: 0.7572373862696445}
- {id: 2, label: BODY, length: 0.03366601452139844, volume: 0.02986529599432825, height: 0.8637820512820514}
- {id: 3, label: HEAD, length: 0.10038234162087503, volume: 0.11910669975186103, height: 0.936390532544379}
- {id: 4, label: ARM_A, length: 0.20360759847218896, volume: 0.07798652959943282,
  height: 0.7573964497041419}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
