id: syn-3299
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: UNLABELED, length: 0.023547188142617914, volume: 0.0007168887030288547,
  height: 0.8444444444444444}
- {id: 1, label: UNLABELED, length: 0.0157120381646257, volume: 0.0010155923292908776,
  height: 0.8719135802469136}
- {id: 2, label: ARM_B, length: 0.1363033993107227, volume: 0.09522671605233288, height: 0.8675912564801456}
- {id: 3, label: LEG_B, length: 0.1950329468981737, volume: 0.24571360296313993, height: 0.27416724901001627}
- {id: 4, label: BODY, length: 0.0800254189793002, volume: 0.034111954119123, height: 0.7876382876382878}
- {id: 5, label: LOWBODY, length: 0.05922528986731787, volume: 0.1580142182926101,
  height: 0.6801535428986412}
- {id: 6, label: HEAD, length: 0.11726136224368615, volume: 0.13656729792699682, height: 0.9388974227683906}
- {id: 7, label: LEG_A, length: 0.1947305695642934, volume: 0.2366330127247745, height: 0.27416724901001627}
- {id: 8, label: ARM_A, length: 0.13890256052201883, volume: 0.09068642093315012,
  height: 0.8675912564801455}
- {id: 9, label: UNLABELED, length: 0.015712038164625703, volume: 0.0005974072525240456,
  height: 0.8719135802469136}
- {id: 10, label: UNLABELED, length: 0.0235471881426179, volume: 0.0007168887030288547,
  height: 0.8444444444444444}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 6]
- [2, 8]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [8, 9]
- [8, 10]
- [9, 10]
