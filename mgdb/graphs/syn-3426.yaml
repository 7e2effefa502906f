id: syn-3426
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.16466256657439382, volume: 0.11115023474178404,
  height: 0.6717752234993613}
- {id: 1, label: LEG_B, length: 0.24932995879697922, volume: 0.21473004694835682,
  height: 0.2444444444444444}
- {id: 2, label: BODY, length: 0.07972157754580657, volume: 0.17816901408450703, height: 0.6481481481481481}
- {id: 3, label: UNLABELED, length: 0.013001155127445773, volume: 0.003345070422535211,
  height: 0.7654320987654322}
- {id: 4, label: HEAD, length: 0.09452188730501665, volume: 0.13292253521126762, height: 0.888888888888889}
- {id: 5, label: LEG_A, length: 0.23681457492209151, volume: 0.2519366197183099, height: 0.2839506172839506}
- {id: 6, label: ARM_A, length: 0.16194827972826653, volume: 0.10774647887323945,
  height: 0.6946502057613168}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
