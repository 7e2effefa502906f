id: syn-3304
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.19953867707008677, volume: 0.10178728391444476,
  height: 0.8113960113960116}
- {id: 1, label: LEG_B, length: 0.2050813366424664, volume: 0.2815704658658072, height: 0.2747967479674796}
- {id: 2, label: BODY, length: 0.06443794460500368, volume: 0.0636976267213595, height: 0.632905982905983}
- {id: 3, label: LOWBODY, length: 0.03847714331619379, volume: 0.047231174919425724,
  height: 0.5951388888888889}
- {id: 4, label: HEAD, length: 0.08784488465369616, volume: 0.1365367711690595, height: 0.8488304093567253}
- {id: 5, label: LEG_A, length: 0.21359102057716678, volume: 0.2682683855845297, height: 0.2747967479674796}
- {id: 6, label: ARM_A, length: 0.19102899313538638, volume: 0.10090829182537356,
  height: 0.8113960113960117}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
