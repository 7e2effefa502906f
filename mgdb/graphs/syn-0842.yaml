id: syn-0842
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.15745133888427038, volume: 0.10940053324159284,
  height: 0.6904342723004694}
- {id: 1, label: LEG_B, length: 0.24057676109311227, volume: 0.21682291218715058,
  height: 0.2746478873239437}
- {id: 2, label: HEAD, length: 0.08730944915677355, volume: 0.1434591898168057, height: 0.8939260563380281}
- {id: 3, label: BODY, length: 0.08856223711859354, volume: 0.1938591210114389, height: 0.6623860811930407}
- {id: 4, label: LEG_A, length: 0.24127991934392692, volume: 0.23600240818783863,
  height: 0.26190476190476186}
- {id: 5, label: ARM_A, length: 0.1848202944033233, volume: 0.1004558355551733, height: 0.6653793730122671}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
