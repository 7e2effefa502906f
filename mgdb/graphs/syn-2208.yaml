id: syn-2208
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.02161614287965252, volume: 0.0012899309507549892,
  height: 0.8238805970149252}
- {id: 1, label: UNLABELED, length: 0.016118442358454395, volume: 0.0006829046209879355,
  height: 0.8470149253731343}
- {id: 2, label: ARM_B, length: 0.15392132389577182, volume: 0.10911298277562792,
  height: 0.8318407960199005}
- {id: 3, label: LEG_B, length: 0.193128984590573, volume: 0.23431216329008275, height: 0.2765339966832504}
- {id: 4, label: BODY, length: 0.07437075422465957, volume: 0.16822217163669476, height: 0.6203358208955223}
- {id: 5, label: HEAD, length: 0.13265817400114452, volume: 0.14432050990211703, height: 0.9150797735460631}
- {id: 6, label: LEG_A, length: 0.20507047571415604, volume: 0.23476743303740802,
  height: 0.26972281449893387}
- {id: 7, label: ARM_A, length: 0.14974720735036978, volume: 0.1050155550497003, height: 0.8304168811116829}
- {id: 8, label: UNLABELED, length: 0.01948508261734653, volume: 0.0011381743683132257,
  height: 0.8451492537313433}
- {id: 9, label: UNLABELED, length: 0.033883412367871846, volume: 0.0011381743683132257,
  height: 0.8134328358208955}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
